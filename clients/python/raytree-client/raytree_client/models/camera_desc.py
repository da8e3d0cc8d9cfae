from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="CameraDesc")



@_attrs_define
class CameraDesc:
    """ 
        Attributes:
            eye (list[float] | Unset):
            fov_y (float | Unset): Vertical field of view in degrees, 0 < fov_y < 180. Default: 40.0.
            height (int | Unset):  Default: 480.
            look_at (list[float] | Unset):
            up (list[float] | Unset):
            width (int | Unset):  Default: 640.
     """

    eye: list[float] | Unset = UNSET
    fov_y: float | Unset = 40.0
    height: int | Unset = 480
    look_at: list[float] | Unset = UNSET
    up: list[float] | Unset = UNSET
    width: int | Unset = 640





    def to_dict(self) -> dict[str, Any]:
        eye: list[float] | Unset = UNSET
        if not isinstance(self.eye, Unset):
            eye = self.eye



        fov_y = self.fov_y

        height = self.height

        look_at: list[float] | Unset = UNSET
        if not isinstance(self.look_at, Unset):
            look_at = self.look_at



        up: list[float] | Unset = UNSET
        if not isinstance(self.up, Unset):
            up = self.up



        width = self.width


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if eye is not UNSET:
            field_dict["eye"] = eye
        if fov_y is not UNSET:
            field_dict["fov_y"] = fov_y
        if height is not UNSET:
            field_dict["height"] = height
        if look_at is not UNSET:
            field_dict["look_at"] = look_at
        if up is not UNSET:
            field_dict["up"] = up
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        eye = cast(list[float], d.pop("eye", UNSET))


        fov_y = d.pop("fov_y", UNSET)

        height = d.pop("height", UNSET)

        look_at = cast(list[float], d.pop("look_at", UNSET))


        up = cast(list[float], d.pop("up", UNSET))


        width = d.pop("width", UNSET)

        camera_desc = cls(
            eye=eye,
            fov_y=fov_y,
            height=height,
            look_at=look_at,
            up=up,
            width=width,
        )

        return camera_desc

