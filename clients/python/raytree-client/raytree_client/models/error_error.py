from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="ErrorError")



@_attrs_define
class ErrorError:
    """ 
        Attributes:
            code (str): A stable machine-readable code: malformed_json, invalid_scene, limit_exceeded, invalid_request,
                bad_request, body_too_large, body_timeout, uri_too_long, header_too_large, unsupported_media_type, unauthorized,
                rate_limited, too_many_jobs, too_many_connections, not_found, expired, not_finished, malformed_nff, queue_full,
                shutting_down, recovering, unavailable, no_pixel_classes, method_not_allowed, budget_exceeded,
                wall_time_exceeded, render_failed, storage_failed, internal.
            message (str):
            path (None | str): The JSON path of the offending value ("" for the body itself), for errors about a value of
                the body; null otherwise, malformed JSON included.
     """

    code: str
    message: str
    path: None | str





    def to_dict(self) -> dict[str, Any]:
        code = self.code

        message = self.message

        path: None | str
        path = self.path


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "code": code,
            "message": message,
            "path": path,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        code = d.pop("code")

        message = d.pop("message")

        def _parse_path(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        path = _parse_path(d.pop("path"))


        error_error = cls(
            code=code,
            message=message,
            path=path,
        )

        return error_error

