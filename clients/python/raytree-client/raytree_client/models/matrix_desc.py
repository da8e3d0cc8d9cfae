from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="MatrixDesc")



@_attrs_define
class MatrixDesc:
    """ 
        Attributes:
            matrix (list[list[float]]):
     """

    matrix: list[list[float]]





    def to_dict(self) -> dict[str, Any]:
        matrix = []
        for matrix_item_data in self.matrix:
            matrix_item = matrix_item_data


            matrix.append(matrix_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "matrix": matrix,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        matrix = []
        _matrix = d.pop("matrix")
        for matrix_item_data in (_matrix):
            matrix_item = cast(list[float], matrix_item_data)

            matrix.append(matrix_item)


        matrix_desc = cls(
            matrix=matrix,
        )

        return matrix_desc

