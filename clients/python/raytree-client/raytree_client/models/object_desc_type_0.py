from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="ObjectDescType0")



@_attrs_define
class ObjectDescType0:
    """ 
        Attributes:
            center (list[float]):
            material (str): Name of a material in `materials`.
            radius (float):
            type_ (Literal['sphere']):
            name (None | str | Unset):
     """

    center: list[float]
    material: str
    radius: float
    type_: Literal['sphere']
    name: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        center = self.center



        material = self.material

        radius = self.radius

        type_ = self.type_

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "center": center,
            "material": material,
            "radius": radius,
            "type": type_,
        })
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        center = cast(list[float], d.pop("center"))


        material = d.pop("material")

        radius = d.pop("radius")

        type_ = cast(Literal['sphere'] , d.pop("type"))
        if type_ != 'sphere':
            raise ValueError(f"type must match const 'sphere', got '{type_}'")

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        object_desc_type_0 = cls(
            center=center,
            material=material,
            radius=radius,
            type_=type_,
            name=name,
        )

        return object_desc_type_0

