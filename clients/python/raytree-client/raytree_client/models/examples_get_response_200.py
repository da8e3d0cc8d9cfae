from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.examples_get_response_200_examples_item import ExamplesGetResponse200ExamplesItem





T = TypeVar("T", bound="ExamplesGetResponse200")



@_attrs_define
class ExamplesGetResponse200:
    """ 
        Attributes:
            examples (list[ExamplesGetResponse200ExamplesItem]):
     """

    examples: list[ExamplesGetResponse200ExamplesItem]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.examples_get_response_200_examples_item import ExamplesGetResponse200ExamplesItem # noqa: PLC0415
        examples = []
        for examples_item_data in self.examples:
            examples_item = examples_item_data.to_dict()
            examples.append(examples_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "examples": examples,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.examples_get_response_200_examples_item import ExamplesGetResponse200ExamplesItem # noqa: PLC0415
        d = dict(src_dict)
        examples = []
        _examples = d.pop("examples")
        for examples_item_data in (_examples):
            examples_item = ExamplesGetResponse200ExamplesItem.from_dict(examples_item_data)



            examples.append(examples_item)


        examples_get_response_200 = cls(
            examples=examples,
        )


        examples_get_response_200.additional_properties = d
        return examples_get_response_200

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
