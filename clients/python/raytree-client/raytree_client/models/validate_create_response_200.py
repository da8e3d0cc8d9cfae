from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.warning import Warning_





T = TypeVar("T", bound="ValidateCreateResponse200")



@_attrs_define
class ValidateCreateResponse200:
    """ 
        Attributes:
            estimated_max_rays (float):
            height (int):
            valid (bool):
            warnings (list[Warning_]):
            width (int):
     """

    estimated_max_rays: float
    height: int
    valid: bool
    warnings: list[Warning_]
    width: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.warning import Warning_ # noqa: PLC0415
        estimated_max_rays = self.estimated_max_rays

        height = self.height

        valid = self.valid

        warnings = []
        for warnings_item_data in self.warnings:
            warnings_item = warnings_item_data.to_dict()
            warnings.append(warnings_item)



        width = self.width


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "estimated_max_rays": estimated_max_rays,
            "height": height,
            "valid": valid,
            "warnings": warnings,
            "width": width,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.warning import Warning_ # noqa: PLC0415
        d = dict(src_dict)
        estimated_max_rays = d.pop("estimated_max_rays")

        height = d.pop("height")

        valid = d.pop("valid")

        warnings = []
        _warnings = d.pop("warnings")
        for warnings_item_data in (_warnings):
            warnings_item = Warning_.from_dict(warnings_item_data)



            warnings.append(warnings_item)


        width = d.pop("width")

        validate_create_response_200 = cls(
            estimated_max_rays=estimated_max_rays,
            height=height,
            valid=valid,
            warnings=warnings,
            width=width,
        )


        validate_create_response_200.additional_properties = d
        return validate_create_response_200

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
