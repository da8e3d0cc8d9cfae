from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Timings")



@_attrs_define
class Timings:
    """ 
        Attributes:
            queued_ms (int): Time spent waiting in the queue (so far, while queued).
            render_ms (int | None | Unset): Time spent rendering (so far, while running); null before the render starts.
     """

    queued_ms: int
    render_ms: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        queued_ms = self.queued_ms

        render_ms: int | None | Unset
        if isinstance(self.render_ms, Unset):
            render_ms = UNSET
        else:
            render_ms = self.render_ms


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "queued_ms": queued_ms,
        })
        if render_ms is not UNSET:
            field_dict["render_ms"] = render_ms

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        queued_ms = d.pop("queued_ms")

        def _parse_render_ms(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        render_ms = _parse_render_ms(d.pop("render_ms", UNSET))


        timings = cls(
            queued_ms=queued_ms,
            render_ms=render_ms,
        )


        timings.additional_properties = d
        return timings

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
