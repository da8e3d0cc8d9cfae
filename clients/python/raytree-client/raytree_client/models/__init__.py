""" Contains all the data models used in inputs/outputs """

from .adaptive_desc import AdaptiveDesc
from .bounds_desc import BoundsDesc
from .camera_desc import CameraDesc
from .error import Error
from .error_error import ErrorError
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
from .light_desc_type_0 import LightDescType0
from .light_desc_type_1 import LightDescType1
from .material_desc import MaterialDesc
from .matrix_desc import MatrixDesc
from .mesh_group_desc import MeshGroupDesc
from .node import Node
from .object_desc_type_0 import ObjectDescType0
from .object_desc_type_1 import ObjectDescType1
from .object_desc_type_2 import ObjectDescType2
from .object_desc_type_3 import ObjectDescType3
from .object_desc_type_4 import ObjectDescType4
from .object_desc_type_5 import ObjectDescType5
from .object_desc_type_6 import ObjectDescType6
from .object_desc_type_7 import ObjectDescType7
from .object_desc_type_8 import ObjectDescType8
from .openapi_get_response_200 import OpenapiGetResponse200
from .pixel_counts import PixelCounts
from .pixel_tree import PixelTree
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
from .sellmeier_desc import SellmeierDesc
from .shadow_json import ShadowJson
from .spectral_ior_desc_type_0 import SpectralIorDescType0
from .spectral_ior_desc_type_1 import SpectralIorDescType1
from .srt_desc import SrtDesc
from .stats import Stats
from .termination import Termination
from .terminations import Terminations
from .texture_desc import TextureDesc
from .texture_kind import TextureKind
from .timings import Timings
from .trace_create_body import TraceCreateBody
from .validate_create_response_200 import ValidateCreateResponse200
from .warning import Warning_

__all__ = (
    "AdaptiveDesc",
    "BoundsDesc",
    "CameraDesc",
    "Error",
    "ErrorError",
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
    "LightDescType0",
    "LightDescType1",
    "MaterialDesc",
    "MatrixDesc",
    "MeshGroupDesc",
    "Node",
    "ObjectDescType0",
    "ObjectDescType1",
    "ObjectDescType2",
    "ObjectDescType3",
    "ObjectDescType4",
    "ObjectDescType5",
    "ObjectDescType6",
    "ObjectDescType7",
    "ObjectDescType8",
    "OpenapiGetResponse200",
    "PixelCounts",
    "PixelTree",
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
    "SellmeierDesc",
    "ShadowJson",
    "SpectralIorDescType0",
    "SpectralIorDescType1",
    "SrtDesc",
    "Stats",
    "Termination",
    "Terminations",
    "TextureDesc",
    "TextureKind",
    "Timings",
    "TraceCreateBody",
    "ValidateCreateResponse200",
    "Warning_",
)
