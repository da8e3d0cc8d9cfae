from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="MeshGroupDesc")



@_attrs_define
class MeshGroupDesc:
    """ A run of a mesh's triangles with its own material.

        Attributes:
            first (int): Index of the run's first triangle.
            material (str):
     """

    first: int
    material: str





    def to_dict(self) -> dict[str, Any]:
        first = self.first

        material = self.material


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "first": first,
            "material": material,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        first = d.pop("first")

        material = d.pop("material")

        mesh_group_desc = cls(
            first=first,
            material=material,
        )

        return mesh_group_desc

