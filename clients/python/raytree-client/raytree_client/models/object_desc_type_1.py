from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="ObjectDescType1")



@_attrs_define
class ObjectDescType1:
    """ The points p with p·normal + offset = 0.

        Attributes:
            material (str): Name of a material in `materials`.
            normal (list[float]):
            type_ (Literal['plane']):
            name (None | str | Unset):
            offset (float | Unset):  Default: 0.0.
     """

    material: str
    normal: list[float]
    type_: Literal['plane']
    name: None | str | Unset = UNSET
    offset: float | Unset = 0.0





    def to_dict(self) -> dict[str, Any]:
        material = self.material

        normal = self.normal



        type_ = self.type_

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        offset = self.offset


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "material": material,
            "normal": normal,
            "type": type_,
        })
        if name is not UNSET:
            field_dict["name"] = name
        if offset is not UNSET:
            field_dict["offset"] = offset

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        material = d.pop("material")

        normal = cast(list[float], d.pop("normal"))


        type_ = cast(Literal['plane'] , d.pop("type"))
        if type_ != 'plane':
            raise ValueError(f"type must match const 'plane', got '{type_}'")

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        offset = d.pop("offset", UNSET)

        object_desc_type_1 = cls(
            material=material,
            normal=normal,
            type_=type_,
            name=name,
            offset=offset,
        )

        return object_desc_type_1

