from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="HalfSpaceDesc")



@_attrs_define
class HalfSpaceDesc:
    """ 
        Attributes:
            normal (list[float]):
            offset (float | Unset): The contract's default: the half-space p·normal − 1 <= 0. Default: -1.0.
     """

    normal: list[float]
    offset: float | Unset = -1.0





    def to_dict(self) -> dict[str, Any]:
        normal = self.normal



        offset = self.offset


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "normal": normal,
        })
        if offset is not UNSET:
            field_dict["offset"] = offset

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        normal = cast(list[float], d.pop("normal"))


        offset = d.pop("offset", UNSET)

        half_space_desc = cls(
            normal=normal,
            offset=offset,
        )

        return half_space_desc

