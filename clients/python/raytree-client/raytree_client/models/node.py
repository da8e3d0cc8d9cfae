from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.ray_kind import RayKind
from ..models.termination import Termination
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.hit_json import HitJson
  from ..models.ior_pair import IorPair
  from ..models.shadow_json import ShadowJson





T = TypeVar("T", bound="Node")



@_attrs_define
class Node:
    """ One NODE of the contract's ray tree. `coefficient` and `ior` are additions: the factor
    this node's colour is multiplied by in its parent's, and the indices of refraction on
    both sides for refraction rays, so a client can check the colour sum and Snell's law.

        Attributes:
            children (list[Node]):
            coefficient (list[float]): A linear RGB triple in f64 (colours, weights and transmittances alike).
            color (list[float]): A linear RGB triple in f64 (colours, weights and transmittances alike).
            depth (int):
            direction (list[float]):
            kind (RayKind):
            local (list[float]): A linear RGB triple in f64 (colours, weights and transmittances alike).
            origin (list[float]):
            shadow_rays (list[ShadowJson]):
            weight (list[float]): A linear RGB triple in f64 (colours, weights and transmittances alike).
            channel (int | None | Unset):
            hit (HitJson | None | Unset):
            ior (IorPair | None | Unset):
            terminated (None | Termination | Unset):
            wavelength (float | None | Unset): The wavelength in nm of a ray of a spectral split (absent otherwise).
     """

    children: list[Node]
    coefficient: list[float]
    color: list[float]
    depth: int
    direction: list[float]
    kind: RayKind
    local: list[float]
    origin: list[float]
    shadow_rays: list[ShadowJson]
    weight: list[float]
    channel: int | None | Unset = UNSET
    hit: HitJson | None | Unset = UNSET
    ior: IorPair | None | Unset = UNSET
    terminated: None | Termination | Unset = UNSET
    wavelength: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.hit_json import HitJson # noqa: PLC0415
        from ..models.ior_pair import IorPair # noqa: PLC0415
        from ..models.shadow_json import ShadowJson # noqa: PLC0415
        children = []
        for children_item_data in self.children:
            children_item = children_item_data.to_dict()
            children.append(children_item)



        coefficient = self.coefficient



        color = self.color



        depth = self.depth

        direction = self.direction



        kind = self.kind.value

        local = self.local



        origin = self.origin



        shadow_rays = []
        for shadow_rays_item_data in self.shadow_rays:
            shadow_rays_item = shadow_rays_item_data.to_dict()
            shadow_rays.append(shadow_rays_item)



        weight = self.weight



        channel: int | None | Unset
        if isinstance(self.channel, Unset):
            channel = UNSET
        else:
            channel = self.channel

        hit: dict[str, Any] | None | Unset
        if isinstance(self.hit, Unset):
            hit = UNSET
        elif isinstance(self.hit, HitJson):
            hit = self.hit.to_dict()
        else:
            hit = self.hit

        ior: dict[str, Any] | None | Unset
        if isinstance(self.ior, Unset):
            ior = UNSET
        elif isinstance(self.ior, IorPair):
            ior = self.ior.to_dict()
        else:
            ior = self.ior

        terminated: None | str | Unset
        if isinstance(self.terminated, Unset):
            terminated = UNSET
        elif isinstance(self.terminated, Termination):
            terminated = self.terminated.value
        else:
            terminated = self.terminated

        wavelength: float | None | Unset
        if isinstance(self.wavelength, Unset):
            wavelength = UNSET
        else:
            wavelength = self.wavelength


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "children": children,
            "coefficient": coefficient,
            "color": color,
            "depth": depth,
            "direction": direction,
            "kind": kind,
            "local": local,
            "origin": origin,
            "shadow_rays": shadow_rays,
            "weight": weight,
        })
        if channel is not UNSET:
            field_dict["channel"] = channel
        if hit is not UNSET:
            field_dict["hit"] = hit
        if ior is not UNSET:
            field_dict["ior"] = ior
        if terminated is not UNSET:
            field_dict["terminated"] = terminated
        if wavelength is not UNSET:
            field_dict["wavelength"] = wavelength

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.hit_json import HitJson # noqa: PLC0415
        from ..models.ior_pair import IorPair # noqa: PLC0415
        from ..models.shadow_json import ShadowJson # noqa: PLC0415
        d = dict(src_dict)
        children = []
        _children = d.pop("children")
        for children_item_data in (_children):
            children_item = Node.from_dict(children_item_data)



            children.append(children_item)


        coefficient = cast(list[float], d.pop("coefficient"))


        color = cast(list[float], d.pop("color"))


        depth = d.pop("depth")

        direction = cast(list[float], d.pop("direction"))


        kind = RayKind(d.pop("kind"))




        local = cast(list[float], d.pop("local"))


        origin = cast(list[float], d.pop("origin"))


        shadow_rays = []
        _shadow_rays = d.pop("shadow_rays")
        for shadow_rays_item_data in (_shadow_rays):
            shadow_rays_item = ShadowJson.from_dict(shadow_rays_item_data)



            shadow_rays.append(shadow_rays_item)


        weight = cast(list[float], d.pop("weight"))


        def _parse_channel(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        channel = _parse_channel(d.pop("channel", UNSET))


        def _parse_hit(data: object) -> HitJson | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                hit_type_0 = HitJson.from_dict(data)



                return hit_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(HitJson | None | Unset, data)

        hit = _parse_hit(d.pop("hit", UNSET))


        def _parse_ior(data: object) -> IorPair | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                ior_type_0 = IorPair.from_dict(data)



                return ior_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(IorPair | None | Unset, data)

        ior = _parse_ior(d.pop("ior", UNSET))


        def _parse_terminated(data: object) -> None | Termination | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                terminated_type_0 = Termination(data)



                return terminated_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Termination | Unset, data)

        terminated = _parse_terminated(d.pop("terminated", UNSET))


        def _parse_wavelength(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        wavelength = _parse_wavelength(d.pop("wavelength", UNSET))


        node = cls(
            children=children,
            coefficient=coefficient,
            color=color,
            depth=depth,
            direction=direction,
            kind=kind,
            local=local,
            origin=origin,
            shadow_rays=shadow_rays,
            weight=weight,
            channel=channel,
            hit=hit,
            ior=ior,
            terminated=terminated,
            wavelength=wavelength,
        )


        node.additional_properties = d
        return node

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
