from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.node import Node





T = TypeVar("T", bound="SampleTree")



@_attrs_define
class SampleTree:
    """ 
        Attributes:
            color (list[float]): A linear RGB triple in f64 (colours, weights and transmittances alike).
            position (list[float]):
            ray (Node): One NODE of the contract's ray tree. `coefficient` and `ior` are additions: the factor
                this node's colour is multiplied by in its parent's, and the indices of refraction on
                both sides for refraction rays, so a client can check the colour sum and Snell's law.
     """

    color: list[float]
    position: list[float]
    ray: Node
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.node import Node # noqa: PLC0415
        color = self.color



        position = self.position



        ray = self.ray.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "color": color,
            "position": position,
            "ray": ray,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.node import Node # noqa: PLC0415
        d = dict(src_dict)
        color = cast(list[float], d.pop("color"))


        position = cast(list[float], d.pop("position"))


        ray = Node.from_dict(d.pop("ray"))




        sample_tree = cls(
            color=color,
            position=position,
            ray=ray,
        )


        sample_tree.additional_properties = d
        return sample_tree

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
