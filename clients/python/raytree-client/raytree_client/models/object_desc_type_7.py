from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="ObjectDescType7")



@_attrs_define
class ObjectDescType7:
    """ 
        Attributes:
            material (str): Name of a material in `materials`.
            positions (list[list[float]]):
            triangles (list[list[int]]):
            type_ (Literal['mesh']):
            name (None | str | Unset):
            normals (list[list[float]] | None | Unset): Per-vertex normals for smooth shading.
     """

    material: str
    positions: list[list[float]]
    triangles: list[list[int]]
    type_: Literal['mesh']
    name: None | str | Unset = UNSET
    normals: list[list[float]] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        material = self.material

        positions = []
        for positions_item_data in self.positions:
            positions_item = positions_item_data


            positions.append(positions_item)



        triangles = []
        for triangles_item_data in self.triangles:
            triangles_item = triangles_item_data


            triangles.append(triangles_item)



        type_ = self.type_

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        normals: list[list[float]] | None | Unset
        if isinstance(self.normals, Unset):
            normals = UNSET
        elif isinstance(self.normals, list):
            normals = []
            for normals_type_0_item_data in self.normals:
                normals_type_0_item = normals_type_0_item_data


                normals.append(normals_type_0_item)


        else:
            normals = self.normals


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "material": material,
            "positions": positions,
            "triangles": triangles,
            "type": type_,
        })
        if name is not UNSET:
            field_dict["name"] = name
        if normals is not UNSET:
            field_dict["normals"] = normals

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        material = d.pop("material")

        positions = []
        _positions = d.pop("positions")
        for positions_item_data in (_positions):
            positions_item = cast(list[float], positions_item_data)

            positions.append(positions_item)


        triangles = []
        _triangles = d.pop("triangles")
        for triangles_item_data in (_triangles):
            triangles_item = cast(list[int], triangles_item_data)

            triangles.append(triangles_item)


        type_ = cast(Literal['mesh'] , d.pop("type"))
        if type_ != 'mesh':
            raise ValueError(f"type must match const 'mesh', got '{type_}'")

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        def _parse_normals(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                normals_type_0 = []
                _normals_type_0 = data
                for normals_type_0_item_data in (_normals_type_0):
                    normals_type_0_item = cast(list[float], normals_type_0_item_data)

                    normals_type_0.append(normals_type_0_item)

                return normals_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        normals = _parse_normals(d.pop("normals", UNSET))


        object_desc_type_7 = cls(
            material=material,
            positions=positions,
            triangles=triangles,
            type_=type_,
            name=name,
            normals=normals,
        )

        return object_desc_type_7

