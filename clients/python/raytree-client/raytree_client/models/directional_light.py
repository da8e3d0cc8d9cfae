from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="DirectionalLight")



@_attrs_define
class DirectionalLight:
    """ 
        Attributes:
            direction (list[float]): Where the light travels.
            type_ (Literal['directional']):
            angular_radius (float | Unset): Angular radius of the light's disc in degrees, as seen by rays that miss
                everything. Default: 0.0.
            color (list[float] | Unset):
     """

    direction: list[float]
    type_: Literal['directional']
    angular_radius: float | Unset = 0.0
    color: list[float] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        direction = self.direction



        type_ = self.type_

        angular_radius = self.angular_radius

        color: list[float] | Unset = UNSET
        if not isinstance(self.color, Unset):
            color = self.color




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "direction": direction,
            "type": type_,
        })
        if angular_radius is not UNSET:
            field_dict["angular_radius"] = angular_radius
        if color is not UNSET:
            field_dict["color"] = color

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        direction = cast(list[float], d.pop("direction"))


        type_ = cast(Literal['directional'] , d.pop("type"))
        if type_ != 'directional':
            raise ValueError(f"type must match const 'directional', got '{type_}'")

        angular_radius = d.pop("angular_radius", UNSET)

        color = cast(list[float], d.pop("color", UNSET))


        directional_light = cls(
            direction=direction,
            type_=type_,
            angular_radius=angular_radius,
            color=color,
        )

        return directional_light

