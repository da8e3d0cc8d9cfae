from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="AdaptiveDesc")



@_attrs_define
class AdaptiveDesc:
    """ 
        Attributes:
            max_samples (int | Unset): Samples of a pixel that needs refinement (its corners are not among them). Default:
                16.
            threshold (float | Unset): Largest sRGB channel difference between a pixel's samples that still counts as flat.
                Default: 0.05.
     """

    max_samples: int | Unset = 16
    threshold: float | Unset = 0.05





    def to_dict(self) -> dict[str, Any]:
        max_samples = self.max_samples

        threshold = self.threshold


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if max_samples is not UNSET:
            field_dict["max_samples"] = max_samples
        if threshold is not UNSET:
            field_dict["threshold"] = threshold

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_samples = d.pop("max_samples", UNSET)

        threshold = d.pop("threshold", UNSET)

        adaptive_desc = cls(
            max_samples=max_samples,
            threshold=threshold,
        )

        return adaptive_desc

