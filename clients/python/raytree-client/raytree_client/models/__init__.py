""" Contains all the data models used in inputs/outputs """

from .adaptive_desc import AdaptiveDesc
from .bounds_desc import BoundsDesc
from .box import Box
from .camera_desc import CameraDesc
from .cauchy import Cauchy
from .cone import Cone
from .directional_light import DirectionalLight
from .error import Error
from .error_error import ErrorError
from .error_error_errors_item import ErrorErrorErrorsItem
from .example_get_response_200 import ExampleGetResponse200
from .examples_get_response_200 import ExamplesGetResponse200
from .examples_get_response_200_examples_item import ExamplesGetResponse200ExamplesItem
from .half_space_desc import HalfSpaceDesc
from .health_get_response_200 import HealthGetResponse200
from .hit_json import HitJson
from .instance_desc import InstanceDesc
from .ior_pair import IorPair
from .job import Job
from .job_links import JobLinks
from .job_state import JobState
from .material_desc import MaterialDesc
from .matrix_desc import MatrixDesc
from .mesh import Mesh
from .mesh_group_desc import MeshGroupDesc
from .node import Node
from .openapi_get_response_200 import OpenapiGetResponse200
from .pixel_counts import PixelCounts
from .pixel_tree import PixelTree
from .plane import Plane
from .point_light import PointLight
from .polygon import Polygon
from .polyhedron import Polyhedron
from .quadric import Quadric
from .ray_counts import RayCounts
from .ray_kind import RayKind
from .raytree_scene_v1 import RaytreeSceneV1
from .raytree_scene_v1_materials import RaytreeSceneV1Materials
from .ready_get_response_200 import ReadyGetResponse200
from .render_desc import RenderDesc
from .renders_events_response_200 import RendersEventsResponse200
from .renders_events_response_200_event import RendersEventsResponse200Event
from .rotate_desc import RotateDesc
from .sample_tree import SampleTree
from .sellmeier import Sellmeier
from .sellmeier_desc import SellmeierDesc
from .shadow_json import ShadowJson
from .sphere import Sphere
from .srt_desc import SrtDesc
from .stats import Stats
from .termination import Termination
from .terminations import Terminations
from .texture_desc import TextureDesc
from .texture_kind import TextureKind
from .timings import Timings
from .trace_create_body import TraceCreateBody
from .triangle import Triangle
from .validate_create_response_200 import ValidateCreateResponse200
from .warning import Warning_

__all__ = (
    "AdaptiveDesc",
    "BoundsDesc",
    "Box",
    "CameraDesc",
    "Cauchy",
    "Cone",
    "DirectionalLight",
    "Error",
    "ErrorError",
    "ErrorErrorErrorsItem",
    "ExampleGetResponse200",
    "ExamplesGetResponse200",
    "ExamplesGetResponse200ExamplesItem",
    "HalfSpaceDesc",
    "HealthGetResponse200",
    "HitJson",
    "InstanceDesc",
    "IorPair",
    "Job",
    "JobLinks",
    "JobState",
    "MaterialDesc",
    "MatrixDesc",
    "Mesh",
    "MeshGroupDesc",
    "Node",
    "OpenapiGetResponse200",
    "PixelCounts",
    "PixelTree",
    "Plane",
    "PointLight",
    "Polygon",
    "Polyhedron",
    "Quadric",
    "RayCounts",
    "RayKind",
    "RaytreeSceneV1",
    "RaytreeSceneV1Materials",
    "ReadyGetResponse200",
    "RenderDesc",
    "RendersEventsResponse200",
    "RendersEventsResponse200Event",
    "RotateDesc",
    "SampleTree",
    "Sellmeier",
    "SellmeierDesc",
    "ShadowJson",
    "Sphere",
    "SrtDesc",
    "Stats",
    "Termination",
    "Terminations",
    "TextureDesc",
    "TextureKind",
    "Timings",
    "TraceCreateBody",
    "Triangle",
    "ValidateCreateResponse200",
    "Warning_",
)
