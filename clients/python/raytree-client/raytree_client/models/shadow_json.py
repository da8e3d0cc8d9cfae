from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="ShadowJson")



@_attrs_define
class ShadowJson:
    """ 
        Attributes:
            direction (list[float]):
            light (int):
            transmittance (list[float]): A linear RGB triple in f64 (colours, weights and transmittances alike).
            distance (float | None | Unset): Null for a directional light (at infinity).
            occluded_by (int | None | Unset):
     """

    direction: list[float]
    light: int
    transmittance: list[float]
    distance: float | None | Unset = UNSET
    occluded_by: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        direction = self.direction



        light = self.light

        transmittance = self.transmittance



        distance: float | None | Unset
        if isinstance(self.distance, Unset):
            distance = UNSET
        else:
            distance = self.distance

        occluded_by: int | None | Unset
        if isinstance(self.occluded_by, Unset):
            occluded_by = UNSET
        else:
            occluded_by = self.occluded_by


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "direction": direction,
            "light": light,
            "transmittance": transmittance,
        })
        if distance is not UNSET:
            field_dict["distance"] = distance
        if occluded_by is not UNSET:
            field_dict["occluded_by"] = occluded_by

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        direction = cast(list[float], d.pop("direction"))


        light = d.pop("light")

        transmittance = cast(list[float], d.pop("transmittance"))


        def _parse_distance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        distance = _parse_distance(d.pop("distance", UNSET))


        def _parse_occluded_by(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        occluded_by = _parse_occluded_by(d.pop("occluded_by", UNSET))


        shadow_json = cls(
            direction=direction,
            light=light,
            transmittance=transmittance,
            distance=distance,
            occluded_by=occluded_by,
        )


        shadow_json.additional_properties = d
        return shadow_json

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
