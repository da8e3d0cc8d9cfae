from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="ErrorErrorErrorsItem")



@_attrs_define
class ErrorErrorErrorsItem:
    """ 
        Attributes:
            message (str):
            path (str):
     """

    message: str
    path: str





    def to_dict(self) -> dict[str, Any]:
        message = self.message

        path = self.path


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "message": message,
            "path": path,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        message = d.pop("message")

        path = d.pop("path")

        error_error_errors_item = cls(
            message=message,
            path=path,
        )

        return error_error_errors_item

