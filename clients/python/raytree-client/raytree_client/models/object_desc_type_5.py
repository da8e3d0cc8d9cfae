from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="ObjectDescType5")



@_attrs_define
class ObjectDescType5:
    """ Planar and simple (convex or concave), at least 3 vertices.

        Attributes:
            material (str): Name of a material in `materials`.
            type_ (Literal['polygon']):
            vertices (list[list[float]]):
            name (None | str | Unset):
     """

    material: str
    type_: Literal['polygon']
    vertices: list[list[float]]
    name: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        material = self.material

        type_ = self.type_

        vertices = []
        for vertices_item_data in self.vertices:
            vertices_item = vertices_item_data


            vertices.append(vertices_item)



        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "material": material,
            "type": type_,
            "vertices": vertices,
        })
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        material = d.pop("material")

        type_ = cast(Literal['polygon'] , d.pop("type"))
        if type_ != 'polygon':
            raise ValueError(f"type must match const 'polygon', got '{type_}'")

        vertices = []
        _vertices = d.pop("vertices")
        for vertices_item_data in (_vertices):
            vertices_item = cast(list[float], vertices_item_data)

            vertices.append(vertices_item)


        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        object_desc_type_5 = cls(
            material=material,
            type_=type_,
            vertices=vertices,
            name=name,
        )

        return object_desc_type_5

