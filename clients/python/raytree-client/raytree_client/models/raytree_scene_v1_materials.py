from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.material_desc import MaterialDesc





T = TypeVar("T", bound="RaytreeSceneV1Materials")



@_attrs_define
class RaytreeSceneV1Materials:
    

    additional_properties: dict[str, MaterialDesc] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.material_desc import MaterialDesc # noqa: PLC0415
        
        field_dict: dict[str, Any] = {}
        for prop_name, prop in self.additional_properties.items():
            field_dict[prop_name] = prop.to_dict()


        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.material_desc import MaterialDesc # noqa: PLC0415
        d = dict(src_dict)
        raytree_scene_v1_materials = cls(
        )


        from ..models.cauchy import Cauchy # noqa: PLC0415
        from ..models.sellmeier import Sellmeier # noqa: PLC0415
        from ..models.texture_desc import TextureDesc # noqa: PLC0415
        additional_properties = {}
        for prop_name, prop_dict in d.items():
            additional_property = MaterialDesc.from_dict(prop_dict)



            additional_properties[prop_name] = additional_property

        raytree_scene_v1_materials.additional_properties = additional_properties
        return raytree_scene_v1_materials

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> MaterialDesc:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: MaterialDesc) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
