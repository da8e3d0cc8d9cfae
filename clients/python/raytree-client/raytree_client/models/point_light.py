from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="PointLight")



@_attrs_define
class PointLight:
    """ 
        Attributes:
            position (list[float]):
            type_ (Literal['point']):
            color (list[float] | Unset):
     """

    position: list[float]
    type_: Literal['point']
    color: list[float] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        position = self.position



        type_ = self.type_

        color: list[float] | Unset = UNSET
        if not isinstance(self.color, Unset):
            color = self.color




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "position": position,
            "type": type_,
        })
        if color is not UNSET:
            field_dict["color"] = color

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        position = cast(list[float], d.pop("position"))


        type_ = cast(Literal['point'] , d.pop("type"))
        if type_ != 'point':
            raise ValueError(f"type must match const 'point', got '{type_}'")

        color = cast(list[float], d.pop("color", UNSET))


        point_light = cls(
            position=position,
            type_=type_,
            color=color,
        )

        return point_light

