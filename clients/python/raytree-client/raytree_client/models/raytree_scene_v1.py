from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.box import Box
  from ..models.camera_desc import CameraDesc
  from ..models.cone import Cone
  from ..models.directional_light import DirectionalLight
  from ..models.instance_desc import InstanceDesc
  from ..models.mesh import Mesh
  from ..models.plane import Plane
  from ..models.point_light import PointLight
  from ..models.polygon import Polygon
  from ..models.polyhedron import Polyhedron
  from ..models.quadric import Quadric
  from ..models.raytree_scene_v1_materials import RaytreeSceneV1Materials
  from ..models.render_desc import RenderDesc
  from ..models.sphere import Sphere
  from ..models.triangle import Triangle





T = TypeVar("T", bound="RaytreeSceneV1")



@_attrs_define
class RaytreeSceneV1:
    """ A scene, generic over the form of its tagged lists so that parsing can first read them as
    raw JSON (keeping the JSON path of every error inside them) and then type each entry.

        Attributes:
            camera (CameraDesc):
            objects (list[Box | Cone | Mesh | Plane | Polygon | Polyhedron | Quadric | Sphere | Triangle]):
            ambient (list[float] | Unset):
            background (list[float] | Unset):
            instances (list[InstanceDesc] | Unset): Copies of named objects placed by a transform of their own, sharing
                their geometry.
            lights (list[DirectionalLight | PointLight] | Unset):
            materials (RaytreeSceneV1Materials | Unset):
            render (RenderDesc | Unset):
     """

    camera: CameraDesc
    objects: list[Box | Cone | Mesh | Plane | Polygon | Polyhedron | Quadric | Sphere | Triangle]
    ambient: list[float] | Unset = UNSET
    background: list[float] | Unset = UNSET
    instances: list[InstanceDesc] | Unset = UNSET
    lights: list[DirectionalLight | PointLight] | Unset = UNSET
    materials: RaytreeSceneV1Materials | Unset = UNSET
    render: RenderDesc | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.box import Box # noqa: PLC0415
        from ..models.camera_desc import CameraDesc # noqa: PLC0415
        from ..models.cone import Cone # noqa: PLC0415
        from ..models.directional_light import DirectionalLight # noqa: PLC0415
        from ..models.instance_desc import InstanceDesc # noqa: PLC0415
        from ..models.mesh import Mesh # noqa: PLC0415
        from ..models.plane import Plane # noqa: PLC0415
        from ..models.point_light import PointLight # noqa: PLC0415
        from ..models.polygon import Polygon # noqa: PLC0415
        from ..models.polyhedron import Polyhedron # noqa: PLC0415
        from ..models.quadric import Quadric # noqa: PLC0415
        from ..models.raytree_scene_v1_materials import RaytreeSceneV1Materials # noqa: PLC0415
        from ..models.render_desc import RenderDesc # noqa: PLC0415
        from ..models.sphere import Sphere # noqa: PLC0415
        from ..models.triangle import Triangle # noqa: PLC0415
        camera = self.camera.to_dict()

        objects = []
        for objects_item_data in self.objects:
            objects_item: dict[str, Any]
            if isinstance(objects_item_data, Sphere):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, Plane):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, Quadric):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, Polyhedron):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, Box):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, Polygon):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, Triangle):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, Cone):
                objects_item = objects_item_data.to_dict()
            else:
                objects_item = objects_item_data.to_dict()

            objects.append(objects_item)



        ambient: list[float] | Unset = UNSET
        if not isinstance(self.ambient, Unset):
            ambient = self.ambient



        background: list[float] | Unset = UNSET
        if not isinstance(self.background, Unset):
            background = self.background



        instances: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.instances, Unset):
            instances = []
            for instances_item_data in self.instances:
                instances_item = instances_item_data.to_dict()
                instances.append(instances_item)



        lights: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.lights, Unset):
            lights = []
            for lights_item_data in self.lights:
                lights_item: dict[str, Any]
                if isinstance(lights_item_data, PointLight):
                    lights_item = lights_item_data.to_dict()
                else:
                    lights_item = lights_item_data.to_dict()

                lights.append(lights_item)



        materials: dict[str, Any] | Unset = UNSET
        if not isinstance(self.materials, Unset):
            materials = self.materials.to_dict()

        render: dict[str, Any] | Unset = UNSET
        if not isinstance(self.render, Unset):
            render = self.render.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "camera": camera,
            "objects": objects,
        })
        if ambient is not UNSET:
            field_dict["ambient"] = ambient
        if background is not UNSET:
            field_dict["background"] = background
        if instances is not UNSET:
            field_dict["instances"] = instances
        if lights is not UNSET:
            field_dict["lights"] = lights
        if materials is not UNSET:
            field_dict["materials"] = materials
        if render is not UNSET:
            field_dict["render"] = render

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.box import Box # noqa: PLC0415
        from ..models.camera_desc import CameraDesc # noqa: PLC0415
        from ..models.cone import Cone # noqa: PLC0415
        from ..models.directional_light import DirectionalLight # noqa: PLC0415
        from ..models.instance_desc import InstanceDesc # noqa: PLC0415
        from ..models.mesh import Mesh # noqa: PLC0415
        from ..models.plane import Plane # noqa: PLC0415
        from ..models.point_light import PointLight # noqa: PLC0415
        from ..models.polygon import Polygon # noqa: PLC0415
        from ..models.polyhedron import Polyhedron # noqa: PLC0415
        from ..models.quadric import Quadric # noqa: PLC0415
        from ..models.raytree_scene_v1_materials import RaytreeSceneV1Materials # noqa: PLC0415
        from ..models.render_desc import RenderDesc # noqa: PLC0415
        from ..models.sphere import Sphere # noqa: PLC0415
        from ..models.triangle import Triangle # noqa: PLC0415
        d = dict(src_dict)
        camera = CameraDesc.from_dict(d.pop("camera"))




        objects = []
        _objects = d.pop("objects")
        for objects_item_data in (_objects):
            def _parse_objects_item(data: object) -> Box | Cone | Mesh | Plane | Polygon | Polyhedron | Quadric | Sphere | Triangle:
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_sphere = Sphere.from_dict(data)



                    return componentsschemas_object_desc_sphere
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_plane = Plane.from_dict(data)



                    return componentsschemas_object_desc_plane
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_quadric = Quadric.from_dict(data)



                    return componentsschemas_object_desc_quadric
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_polyhedron = Polyhedron.from_dict(data)



                    return componentsschemas_object_desc_polyhedron
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_box = Box.from_dict(data)



                    return componentsschemas_object_desc_box
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_polygon = Polygon.from_dict(data)



                    return componentsschemas_object_desc_polygon
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_triangle = Triangle.from_dict(data)



                    return componentsschemas_object_desc_triangle
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_cone = Cone.from_dict(data)



                    return componentsschemas_object_desc_cone
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_object_desc_mesh = Mesh.from_dict(data)



                return componentsschemas_object_desc_mesh

            objects_item = _parse_objects_item(objects_item_data)

            objects.append(objects_item)


        ambient = cast(list[float], d.pop("ambient", UNSET))


        background = cast(list[float], d.pop("background", UNSET))


        _instances = d.pop("instances", UNSET)
        instances: list[InstanceDesc] | Unset = UNSET
        if _instances is not UNSET:
            instances = []
            for instances_item_data in _instances:
                instances_item = InstanceDesc.from_dict(instances_item_data)



                instances.append(instances_item)


        _lights = d.pop("lights", UNSET)
        lights: list[DirectionalLight | PointLight] | Unset = UNSET
        if _lights is not UNSET:
            lights = []
            for lights_item_data in _lights:
                def _parse_lights_item(data: object) -> DirectionalLight | PointLight:
                    try:
                        if not isinstance(data, dict):
                            raise TypeError()
                        componentsschemas_light_desc_point_light = PointLight.from_dict(data)



                        return componentsschemas_light_desc_point_light
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_light_desc_directional_light = DirectionalLight.from_dict(data)



                    return componentsschemas_light_desc_directional_light

                lights_item = _parse_lights_item(lights_item_data)

                lights.append(lights_item)


        _materials = d.pop("materials", UNSET)
        materials: RaytreeSceneV1Materials | Unset
        if isinstance(_materials,  Unset):
            materials = UNSET
        else:
            materials = RaytreeSceneV1Materials.from_dict(_materials)




        _render = d.pop("render", UNSET)
        render: RenderDesc | Unset
        if isinstance(_render,  Unset):
            render = UNSET
        else:
            render = RenderDesc.from_dict(_render)




        raytree_scene_v1 = cls(
            camera=camera,
            objects=objects,
            ambient=ambient,
            background=background,
            instances=instances,
            lights=lights,
            materials=materials,
            render=render,
        )

        return raytree_scene_v1

