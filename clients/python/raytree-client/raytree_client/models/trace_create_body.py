from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.raytree_scene_v1 import RaytreeSceneV1





T = TypeVar("T", bound="TraceCreateBody")



@_attrs_define
class TraceCreateBody:
    """ 
        Attributes:
            pixel (list[int]):
            scene (RaytreeSceneV1): A scene, generic over the form of its tagged lists so that parsing can first read them
                as
                raw JSON (keeping the JSON path of every error inside them) and then type each entry.
     """

    pixel: list[int]
    scene: RaytreeSceneV1





    def to_dict(self) -> dict[str, Any]:
        from ..models.raytree_scene_v1 import RaytreeSceneV1 # noqa: PLC0415
        pixel = self.pixel



        scene = self.scene.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "pixel": pixel,
            "scene": scene,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.raytree_scene_v1 import RaytreeSceneV1 # noqa: PLC0415
        d = dict(src_dict)
        pixel = cast(list[int], d.pop("pixel"))


        scene = RaytreeSceneV1.from_dict(d.pop("scene"))




        trace_create_body = cls(
            pixel=pixel,
            scene=scene,
        )

        return trace_create_body

