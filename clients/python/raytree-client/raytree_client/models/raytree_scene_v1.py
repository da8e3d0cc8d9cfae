from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.camera_desc import CameraDesc
  from ..models.instance_desc import InstanceDesc
  from ..models.light_desc_type_0 import LightDescType0
  from ..models.light_desc_type_1 import LightDescType1
  from ..models.object_desc_type_0 import ObjectDescType0
  from ..models.object_desc_type_1 import ObjectDescType1
  from ..models.object_desc_type_2 import ObjectDescType2
  from ..models.object_desc_type_3 import ObjectDescType3
  from ..models.object_desc_type_4 import ObjectDescType4
  from ..models.object_desc_type_5 import ObjectDescType5
  from ..models.object_desc_type_6 import ObjectDescType6
  from ..models.object_desc_type_7 import ObjectDescType7
  from ..models.object_desc_type_8 import ObjectDescType8
  from ..models.raytree_scene_v1_materials import RaytreeSceneV1Materials
  from ..models.render_desc import RenderDesc





T = TypeVar("T", bound="RaytreeSceneV1")



@_attrs_define
class RaytreeSceneV1:
    """ A scene, generic over the form of its tagged lists so that parsing can first read them as
    raw JSON (keeping the JSON path of every error inside them) and then type each entry.

        Attributes:
            camera (CameraDesc):
            objects (list[ObjectDescType0 | ObjectDescType1 | ObjectDescType2 | ObjectDescType3 | ObjectDescType4 |
                ObjectDescType5 | ObjectDescType6 | ObjectDescType7 | ObjectDescType8]):
            ambient (list[float] | Unset):
            background (list[float] | Unset):
            instances (list[InstanceDesc] | Unset): Copies of named objects placed by a transform of their own, sharing
                their geometry.
            lights (list[LightDescType0 | LightDescType1] | Unset):
            materials (RaytreeSceneV1Materials | Unset):
            render (RenderDesc | Unset):
     """

    camera: CameraDesc
    objects: list[ObjectDescType0 | ObjectDescType1 | ObjectDescType2 | ObjectDescType3 | ObjectDescType4 | ObjectDescType5 | ObjectDescType6 | ObjectDescType7 | ObjectDescType8]
    ambient: list[float] | Unset = UNSET
    background: list[float] | Unset = UNSET
    instances: list[InstanceDesc] | Unset = UNSET
    lights: list[LightDescType0 | LightDescType1] | Unset = UNSET
    materials: RaytreeSceneV1Materials | Unset = UNSET
    render: RenderDesc | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.camera_desc import CameraDesc # noqa: PLC0415
        from ..models.instance_desc import InstanceDesc # noqa: PLC0415
        from ..models.light_desc_type_0 import LightDescType0 # noqa: PLC0415
        from ..models.light_desc_type_1 import LightDescType1 # noqa: PLC0415
        from ..models.object_desc_type_0 import ObjectDescType0 # noqa: PLC0415
        from ..models.object_desc_type_1 import ObjectDescType1 # noqa: PLC0415
        from ..models.object_desc_type_2 import ObjectDescType2 # noqa: PLC0415
        from ..models.object_desc_type_3 import ObjectDescType3 # noqa: PLC0415
        from ..models.object_desc_type_4 import ObjectDescType4 # noqa: PLC0415
        from ..models.object_desc_type_5 import ObjectDescType5 # noqa: PLC0415
        from ..models.object_desc_type_6 import ObjectDescType6 # noqa: PLC0415
        from ..models.object_desc_type_7 import ObjectDescType7 # noqa: PLC0415
        from ..models.object_desc_type_8 import ObjectDescType8 # noqa: PLC0415
        from ..models.raytree_scene_v1_materials import RaytreeSceneV1Materials # noqa: PLC0415
        from ..models.render_desc import RenderDesc # noqa: PLC0415
        camera = self.camera.to_dict()

        objects = []
        for objects_item_data in self.objects:
            objects_item: dict[str, Any]
            if isinstance(objects_item_data, ObjectDescType0):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, ObjectDescType1):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, ObjectDescType2):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, ObjectDescType3):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, ObjectDescType4):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, ObjectDescType5):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, ObjectDescType6):
                objects_item = objects_item_data.to_dict()
            elif isinstance(objects_item_data, ObjectDescType7):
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
                if isinstance(lights_item_data, LightDescType0):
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
        from ..models.camera_desc import CameraDesc # noqa: PLC0415
        from ..models.instance_desc import InstanceDesc # noqa: PLC0415
        from ..models.light_desc_type_0 import LightDescType0 # noqa: PLC0415
        from ..models.light_desc_type_1 import LightDescType1 # noqa: PLC0415
        from ..models.object_desc_type_0 import ObjectDescType0 # noqa: PLC0415
        from ..models.object_desc_type_1 import ObjectDescType1 # noqa: PLC0415
        from ..models.object_desc_type_2 import ObjectDescType2 # noqa: PLC0415
        from ..models.object_desc_type_3 import ObjectDescType3 # noqa: PLC0415
        from ..models.object_desc_type_4 import ObjectDescType4 # noqa: PLC0415
        from ..models.object_desc_type_5 import ObjectDescType5 # noqa: PLC0415
        from ..models.object_desc_type_6 import ObjectDescType6 # noqa: PLC0415
        from ..models.object_desc_type_7 import ObjectDescType7 # noqa: PLC0415
        from ..models.object_desc_type_8 import ObjectDescType8 # noqa: PLC0415
        from ..models.raytree_scene_v1_materials import RaytreeSceneV1Materials # noqa: PLC0415
        from ..models.render_desc import RenderDesc # noqa: PLC0415
        d = dict(src_dict)
        camera = CameraDesc.from_dict(d.pop("camera"))




        objects = []
        _objects = d.pop("objects")
        for objects_item_data in (_objects):
            def _parse_objects_item(data: object) -> ObjectDescType0 | ObjectDescType1 | ObjectDescType2 | ObjectDescType3 | ObjectDescType4 | ObjectDescType5 | ObjectDescType6 | ObjectDescType7 | ObjectDescType8:
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_type_0 = ObjectDescType0.from_dict(data)



                    return componentsschemas_object_desc_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_type_1 = ObjectDescType1.from_dict(data)



                    return componentsschemas_object_desc_type_1
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_type_2 = ObjectDescType2.from_dict(data)



                    return componentsschemas_object_desc_type_2
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_type_3 = ObjectDescType3.from_dict(data)



                    return componentsschemas_object_desc_type_3
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_type_4 = ObjectDescType4.from_dict(data)



                    return componentsschemas_object_desc_type_4
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_type_5 = ObjectDescType5.from_dict(data)



                    return componentsschemas_object_desc_type_5
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_type_6 = ObjectDescType6.from_dict(data)



                    return componentsschemas_object_desc_type_6
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_object_desc_type_7 = ObjectDescType7.from_dict(data)



                    return componentsschemas_object_desc_type_7
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_object_desc_type_8 = ObjectDescType8.from_dict(data)



                return componentsschemas_object_desc_type_8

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
        lights: list[LightDescType0 | LightDescType1] | Unset = UNSET
        if _lights is not UNSET:
            lights = []
            for lights_item_data in _lights:
                def _parse_lights_item(data: object) -> LightDescType0 | LightDescType1:
                    try:
                        if not isinstance(data, dict):
                            raise TypeError()
                        componentsschemas_light_desc_type_0 = LightDescType0.from_dict(data)



                        return componentsschemas_light_desc_type_0
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_light_desc_type_1 = LightDescType1.from_dict(data)



                    return componentsschemas_light_desc_type_1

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

