from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="JobLinks")



@_attrs_define
class JobLinks:
    """ Where to find the job, its image, a pixel's ray tree (fill in x and y) and its events.

        Attributes:
            events (str):
            image (str):
            self_ (str):
            trace (str):
     """

    events: str
    image: str
    self_: str
    trace: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        events = self.events

        image = self.image

        self_ = self.self_

        trace = self.trace


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "events": events,
            "image": image,
            "self": self_,
            "trace": trace,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        events = d.pop("events")

        image = d.pop("image")

        self_ = d.pop("self")

        trace = d.pop("trace")

        job_links = cls(
            events=events,
            image=image,
            self_=self_,
            trace=trace,
        )


        job_links.additional_properties = d
        return job_links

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
