from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="SellmeierDesc")



@_attrs_define
class SellmeierDesc:
    """ 
        Attributes:
            b (list[float]):
            c (list[float]):
     """

    b: list[float]
    c: list[float]





    def to_dict(self) -> dict[str, Any]:
        b = self.b



        c = self.c




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "b": b,
            "c": c,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        b = cast(list[float], d.pop("b"))


        c = cast(list[float], d.pop("c"))


        sellmeier_desc = cls(
            b=b,
            c=c,
        )

        return sellmeier_desc

