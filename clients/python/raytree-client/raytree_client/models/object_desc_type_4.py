from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="ObjectDescType4")



@_attrs_define
class ObjectDescType4:
    """ 
        Attributes:
            material (str): Name of a material in `materials`.
            max_ (list[float]):
            min_ (list[float]):
            type_ (Literal['box']):
            name (None | str | Unset):
     """

    material: str
    max_: list[float]
    min_: list[float]
    type_: Literal['box']
    name: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        material = self.material

        max_ = self.max_



        min_ = self.min_



        type_ = self.type_

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "material": material,
            "max": max_,
            "min": min_,
            "type": type_,
        })
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        material = d.pop("material")

        max_ = cast(list[float], d.pop("max"))


        min_ = cast(list[float], d.pop("min"))


        type_ = cast(Literal['box'] , d.pop("type"))
        if type_ != 'box':
            raise ValueError(f"type must match const 'box', got '{type_}'")

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        object_desc_type_4 = cls(
            material=material,
            max_=max_,
            min_=min_,
            type_=type_,
            name=name,
        )

        return object_desc_type_4

