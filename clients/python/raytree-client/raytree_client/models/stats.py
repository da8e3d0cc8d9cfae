from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.pixel_counts import PixelCounts
  from ..models.ray_counts import RayCounts
  from ..models.terminations import Terminations





T = TypeVar("T", bound="Stats")



@_attrs_define
class Stats:
    """ 
        Attributes:
            pixels (PixelCounts): How adaptive sampling treated the pixels (all zero for uniform sampling).
            rays (RayCounts):
            terminated (Terminations): Why branches of the ray tree ended.
     """

    pixels: PixelCounts
    rays: RayCounts
    terminated: Terminations
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.pixel_counts import PixelCounts # noqa: PLC0415
        from ..models.ray_counts import RayCounts # noqa: PLC0415
        from ..models.terminations import Terminations # noqa: PLC0415
        pixels = self.pixels.to_dict()

        rays = self.rays.to_dict()

        terminated = self.terminated.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "pixels": pixels,
            "rays": rays,
            "terminated": terminated,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pixel_counts import PixelCounts # noqa: PLC0415
        from ..models.ray_counts import RayCounts # noqa: PLC0415
        from ..models.terminations import Terminations # noqa: PLC0415
        d = dict(src_dict)
        pixels = PixelCounts.from_dict(d.pop("pixels"))




        rays = RayCounts.from_dict(d.pop("rays"))




        terminated = Terminations.from_dict(d.pop("terminated"))




        stats = cls(
            pixels=pixels,
            rays=rays,
            terminated=terminated,
        )


        stats.additional_properties = d
        return stats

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
