from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.texture_kind import TextureKind
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="TextureDesc")



@_attrs_define
class TextureDesc:
    """ 
        Attributes:
            type_ (TextureKind):
            colors (list[list[float]] | Unset):
            size (float | Unset):  Default: 1.0.
     """

    type_: TextureKind
    colors: list[list[float]] | Unset = UNSET
    size: float | Unset = 1.0





    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_.value

        colors: list[list[float]] | Unset = UNSET
        if not isinstance(self.colors, Unset):
            colors = []
            for colors_item_data in self.colors:
                colors_item = colors_item_data


                colors.append(colors_item)



        size = self.size


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "type": type_,
        })
        if colors is not UNSET:
            field_dict["colors"] = colors
        if size is not UNSET:
            field_dict["size"] = size

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        type_ = TextureKind(d.pop("type"))




        _colors = d.pop("colors", UNSET)
        colors: list[list[float]] | Unset = UNSET
        if _colors is not UNSET:
            colors = []
            for colors_item_data in _colors:
                colors_item = cast(list[float], colors_item_data)

                colors.append(colors_item)


        size = d.pop("size", UNSET)

        texture_desc = cls(
            type_=type_,
            colors=colors,
            size=size,
        )

        return texture_desc

