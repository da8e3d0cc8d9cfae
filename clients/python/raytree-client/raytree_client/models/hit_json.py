from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="HitJson")



@_attrs_define
class HitJson:
    """ 
        Attributes:
            inside (bool):
            material (str):
            normal (list[float]):
            object_ (int):
            point (list[float]):
            t (float):
            instance (int | None | Unset): For a hit on an instance: its index in the scene's `instances` (`object` is then
                the
                object it copies).
            name (None | str | Unset):
            primitive (int | None | Unset):
            texture_point (list[float] | None | Unset): On a textured object: where, in the object's own space (before its
                `transform` and
                its instance's), the texture was read.
     """

    inside: bool
    material: str
    normal: list[float]
    object_: int
    point: list[float]
    t: float
    instance: int | None | Unset = UNSET
    name: None | str | Unset = UNSET
    primitive: int | None | Unset = UNSET
    texture_point: list[float] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        inside = self.inside

        material = self.material

        normal = self.normal



        object_ = self.object_

        point = self.point



        t = self.t

        instance: int | None | Unset
        if isinstance(self.instance, Unset):
            instance = UNSET
        else:
            instance = self.instance

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        primitive: int | None | Unset
        if isinstance(self.primitive, Unset):
            primitive = UNSET
        else:
            primitive = self.primitive

        texture_point: list[float] | None | Unset
        if isinstance(self.texture_point, Unset):
            texture_point = UNSET
        elif isinstance(self.texture_point, list):
            texture_point = self.texture_point


        else:
            texture_point = self.texture_point


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "inside": inside,
            "material": material,
            "normal": normal,
            "object": object_,
            "point": point,
            "t": t,
        })
        if instance is not UNSET:
            field_dict["instance"] = instance
        if name is not UNSET:
            field_dict["name"] = name
        if primitive is not UNSET:
            field_dict["primitive"] = primitive
        if texture_point is not UNSET:
            field_dict["texture_point"] = texture_point

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        inside = d.pop("inside")

        material = d.pop("material")

        normal = cast(list[float], d.pop("normal"))


        object_ = d.pop("object")

        point = cast(list[float], d.pop("point"))


        t = d.pop("t")

        def _parse_instance(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        instance = _parse_instance(d.pop("instance", UNSET))


        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        def _parse_primitive(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        primitive = _parse_primitive(d.pop("primitive", UNSET))


        def _parse_texture_point(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                texture_point_type_0 = cast(list[float], data)

                return texture_point_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        texture_point = _parse_texture_point(d.pop("texture_point", UNSET))


        hit_json = cls(
            inside=inside,
            material=material,
            normal=normal,
            object_=object_,
            point=point,
            t=t,
            instance=instance,
            name=name,
            primitive=primitive,
            texture_point=texture_point,
        )


        hit_json.additional_properties = d
        return hit_json

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
