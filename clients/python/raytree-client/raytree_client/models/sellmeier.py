from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.sellmeier_desc import SellmeierDesc





T = TypeVar("T", bound="Sellmeier")



@_attrs_define
class Sellmeier:
    """ n(λ)² = 1 + Σ bᵢ λ² / (λ² − cᵢ), λ in µm, cᵢ in µm² (a glass catalogue's B1..B3, C1..C3).

        Attributes:
            sellmeier (SellmeierDesc):
     """

    sellmeier: SellmeierDesc





    def to_dict(self) -> dict[str, Any]:
        from ..models.sellmeier_desc import SellmeierDesc # noqa: PLC0415
        sellmeier = self.sellmeier.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sellmeier": sellmeier,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.sellmeier_desc import SellmeierDesc # noqa: PLC0415
        d = dict(src_dict)
        sellmeier = SellmeierDesc.from_dict(d.pop("sellmeier"))




        sellmeier = cls(
            sellmeier=sellmeier,
        )

        return sellmeier

