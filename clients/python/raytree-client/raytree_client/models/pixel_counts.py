from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="PixelCounts")



@_attrs_define
class PixelCounts:
    """ How adaptive sampling treated the pixels (all zero for uniform sampling).

        Attributes:
            checked (int): Next to a busy pixel, or its corners faintly apart: four more samples, which agreed;
                the mean of all eight.
            refined (int): Supersampled: the mean of the whole `max_samples` pattern, the corners only probes.
            smooth (int): Its corners agreed within a quarter of the threshold, its neighbours' within the
                threshold: the mean of its four corners.
     """

    checked: int
    refined: int
    smooth: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        checked = self.checked

        refined = self.refined

        smooth = self.smooth


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "checked": checked,
            "refined": refined,
            "smooth": smooth,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        checked = d.pop("checked")

        refined = d.pop("refined")

        smooth = d.pop("smooth")

        pixel_counts = cls(
            checked=checked,
            refined=refined,
            smooth=smooth,
        )


        pixel_counts.additional_properties = d
        return pixel_counts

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
