from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.rotate_desc import RotateDesc





T = TypeVar("T", bound="SrtDesc")



@_attrs_define
class SrtDesc:
    """ 
        Attributes:
            rotate (None | RotateDesc | Unset):
            scale (float | list[float] | None | Unset):
            translate (list[float] | None | Unset):
     """

    rotate: None | RotateDesc | Unset = UNSET
    scale: float | list[float] | None | Unset = UNSET
    translate: list[float] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.rotate_desc import RotateDesc # noqa: PLC0415
        rotate: dict[str, Any] | None | Unset
        if isinstance(self.rotate, Unset):
            rotate = UNSET
        elif isinstance(self.rotate, RotateDesc):
            rotate = self.rotate.to_dict()
        else:
            rotate = self.rotate

        scale: float | list[float] | None | Unset
        if isinstance(self.scale, Unset):
            scale = UNSET
        elif isinstance(self.scale, list):
            scale = self.scale


        else:
            scale = self.scale

        translate: list[float] | None | Unset
        if isinstance(self.translate, Unset):
            translate = UNSET
        elif isinstance(self.translate, list):
            translate = self.translate


        else:
            translate = self.translate


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if rotate is not UNSET:
            field_dict["rotate"] = rotate
        if scale is not UNSET:
            field_dict["scale"] = scale
        if translate is not UNSET:
            field_dict["translate"] = translate

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.rotate_desc import RotateDesc # noqa: PLC0415
        d = dict(src_dict)
        def _parse_rotate(data: object) -> None | RotateDesc | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                rotate_type_0 = RotateDesc.from_dict(data)



                return rotate_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | RotateDesc | Unset, data)

        rotate = _parse_rotate(d.pop("rotate", UNSET))


        def _parse_scale(data: object) -> float | list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_scale_desc_type_1 = cast(list[float], data)

                return componentsschemas_scale_desc_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | list[float] | None | Unset, data)

        scale = _parse_scale(d.pop("scale", UNSET))


        def _parse_translate(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                translate_type_0 = cast(list[float], data)

                return translate_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        translate = _parse_translate(d.pop("translate", UNSET))


        srt_desc = cls(
            rotate=rotate,
            scale=scale,
            translate=translate,
        )

        return srt_desc

