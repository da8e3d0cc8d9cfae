from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="RotateDesc")



@_attrs_define
class RotateDesc:
    """ 
        Attributes:
            axis (list[float]):
            degrees (float):
     """

    axis: list[float]
    degrees: float





    def to_dict(self) -> dict[str, Any]:
        axis = self.axis



        degrees = self.degrees


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "axis": axis,
            "degrees": degrees,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        axis = cast(list[float], d.pop("axis"))


        degrees = d.pop("degrees")

        rotate_desc = cls(
            axis=axis,
            degrees=degrees,
        )

        return rotate_desc

