from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="Terminations")



@_attrs_define
class Terminations:
    """ Why branches of the ray tree ended.

        Attributes:
            max_depth (int):
            min_weight (int):
            miss (int):
            total_internal_reflection (int):
     """

    max_depth: int
    min_weight: int
    miss: int
    total_internal_reflection: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        max_depth = self.max_depth

        min_weight = self.min_weight

        miss = self.miss

        total_internal_reflection = self.total_internal_reflection


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "max_depth": max_depth,
            "min_weight": min_weight,
            "miss": miss,
            "total_internal_reflection": total_internal_reflection,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_depth = d.pop("max_depth")

        min_weight = d.pop("min_weight")

        miss = d.pop("miss")

        total_internal_reflection = d.pop("total_internal_reflection")

        terminations = cls(
            max_depth=max_depth,
            min_weight=min_weight,
            miss=miss,
            total_internal_reflection=total_internal_reflection,
        )


        terminations.additional_properties = d
        return terminations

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
