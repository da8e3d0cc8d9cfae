from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.error_error_errors_item import ErrorErrorErrorsItem





T = TypeVar("T", bound="ErrorError")



@_attrs_define
class ErrorError:
    """ 
        Attributes:
            code (str): A stable machine-readable code: malformed_json, invalid_scene, limit_exceeded, invalid_request,
                bad_request, body_too_large, body_timeout, uri_too_long, header_too_large, unsupported_media_type, unauthorized,
                rate_limited, too_many_jobs, too_many_connections, not_found, expired, lost, not_finished, malformed_nff,
                queue_full, shutting_down, recovering, unavailable, no_pixel_classes, method_not_allowed, budget_exceeded,
                wall_time_exceeded, render_failed, storage_failed, internal.
            message (str):
            path (None | str): The JSON path of the offending value ("" for the body itself), for errors about a value of
                the body; null otherwise, malformed JSON included.
            errors (list[ErrorErrorErrorsItem] | Unset): For a scene refused (invalid_scene, limit_exceeded): every fault
                found, the first being the one of `message` and `path`, in the scene's order, at most 20. A scene with three
                faults is told all three at once.
     """

    code: str
    message: str
    path: None | str
    errors: list[ErrorErrorErrorsItem] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.error_error_errors_item import ErrorErrorErrorsItem # noqa: PLC0415
        code = self.code

        message = self.message

        path: None | str
        path = self.path

        errors: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.errors, Unset):
            errors = []
            for errors_item_data in self.errors:
                errors_item = errors_item_data.to_dict()
                errors.append(errors_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "code": code,
            "message": message,
            "path": path,
        })
        if errors is not UNSET:
            field_dict["errors"] = errors

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.error_error_errors_item import ErrorErrorErrorsItem # noqa: PLC0415
        d = dict(src_dict)
        code = d.pop("code")

        message = d.pop("message")

        def _parse_path(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        path = _parse_path(d.pop("path"))


        _errors = d.pop("errors", UNSET)
        errors: list[ErrorErrorErrorsItem] | Unset = UNSET
        if _errors is not UNSET:
            errors = []
            for errors_item_data in _errors:
                errors_item = ErrorErrorErrorsItem.from_dict(errors_item_data)



                errors.append(errors_item)


        error_error = cls(
            code=code,
            message=message,
            path=path,
            errors=errors,
        )

        return error_error

