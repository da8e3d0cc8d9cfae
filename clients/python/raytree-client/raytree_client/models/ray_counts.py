from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="RayCounts")



@_attrs_define
class RayCounts:
    """ 
        Attributes:
            primary (int):
            reflection (int):
            refraction (int):
            shadow (int):
     """

    primary: int
    reflection: int
    refraction: int
    shadow: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        primary = self.primary

        reflection = self.reflection

        refraction = self.refraction

        shadow = self.shadow


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "primary": primary,
            "reflection": reflection,
            "refraction": refraction,
            "shadow": shadow,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        primary = d.pop("primary")

        reflection = d.pop("reflection")

        refraction = d.pop("refraction")

        shadow = d.pop("shadow")

        ray_counts = cls(
            primary=primary,
            reflection=reflection,
            refraction=refraction,
            shadow=shadow,
        )


        ray_counts.additional_properties = d
        return ray_counts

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
