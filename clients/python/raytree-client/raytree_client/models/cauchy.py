from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="Cauchy")



@_attrs_define
class Cauchy:
    """ `[A, B]`: n(λ) = A + B / λ², λ in µm.

        Attributes:
            cauchy (list[float]):
     """

    cauchy: list[float]





    def to_dict(self) -> dict[str, Any]:
        cauchy = self.cauchy




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "cauchy": cauchy,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cauchy = cast(list[float], d.pop("cauchy"))


        cauchy = cls(
            cauchy=cauchy,
        )

        return cauchy

