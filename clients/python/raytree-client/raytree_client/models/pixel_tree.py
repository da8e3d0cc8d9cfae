from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.sample_tree import SampleTree
  from ..models.stats import Stats





T = TypeVar("T", bound="PixelTree")



@_attrs_define
class PixelTree:
    """ The ray tree of one pixel: the response of the trace endpoint.

        Attributes:
            color (list[float]): A linear RGB triple in f64 (colours, weights and transmittances alike).
            pixel (list[int]):
            probes (list[SampleTree]): Adaptive sampling, refined pixels only: the samples near the pixel's four corners
                (top
                left, top right, bottom left, bottom right; each within a quarter pixel of its corner
                and shared with the pixels that meet there), which decided to supersample it and are
                not part of its colour. Other pixels list their corners first among `samples`.
            samples (list[SampleTree]): The samples whose mean is `color`.
            stats (Stats):
     """

    color: list[float]
    pixel: list[int]
    probes: list[SampleTree]
    samples: list[SampleTree]
    stats: Stats
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.sample_tree import SampleTree # noqa: PLC0415
        from ..models.stats import Stats # noqa: PLC0415
        color = self.color



        pixel = self.pixel



        probes = []
        for probes_item_data in self.probes:
            probes_item = probes_item_data.to_dict()
            probes.append(probes_item)



        samples = []
        for samples_item_data in self.samples:
            samples_item = samples_item_data.to_dict()
            samples.append(samples_item)



        stats = self.stats.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "color": color,
            "pixel": pixel,
            "probes": probes,
            "samples": samples,
            "stats": stats,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.sample_tree import SampleTree # noqa: PLC0415
        from ..models.stats import Stats # noqa: PLC0415
        d = dict(src_dict)
        color = cast(list[float], d.pop("color"))


        pixel = cast(list[int], d.pop("pixel"))


        probes = []
        _probes = d.pop("probes")
        for probes_item_data in (_probes):
            probes_item = SampleTree.from_dict(probes_item_data)



            probes.append(probes_item)


        samples = []
        _samples = d.pop("samples")
        for samples_item_data in (_samples):
            samples_item = SampleTree.from_dict(samples_item_data)



            samples.append(samples_item)


        stats = Stats.from_dict(d.pop("stats"))




        pixel_tree = cls(
            color=color,
            pixel=pixel,
            probes=probes,
            samples=samples,
            stats=stats,
        )


        pixel_tree.additional_properties = d
        return pixel_tree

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
