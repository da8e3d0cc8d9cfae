from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast

if TYPE_CHECKING:
  from ..models.half_space_desc import HalfSpaceDesc





T = TypeVar("T", bound="ObjectDescType3")



@_attrs_define
class ObjectDescType3:
    """ Convex: the intersection of the half-spaces p·normal + offset <= 0; must be bounded.

        Attributes:
            material (str): Name of a material in `materials`.
            planes (list[HalfSpaceDesc]):
            type_ (Literal['polyhedron']):
            name (None | str | Unset):
     """

    material: str
    planes: list[HalfSpaceDesc]
    type_: Literal['polyhedron']
    name: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.half_space_desc import HalfSpaceDesc # noqa: PLC0415
        material = self.material

        planes = []
        for planes_item_data in self.planes:
            planes_item = planes_item_data.to_dict()
            planes.append(planes_item)



        type_ = self.type_

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "material": material,
            "planes": planes,
            "type": type_,
        })
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.half_space_desc import HalfSpaceDesc # noqa: PLC0415
        d = dict(src_dict)
        material = d.pop("material")

        planes = []
        _planes = d.pop("planes")
        for planes_item_data in (_planes):
            planes_item = HalfSpaceDesc.from_dict(planes_item_data)



            planes.append(planes_item)


        type_ = cast(Literal['polyhedron'] , d.pop("type"))
        if type_ != 'polyhedron':
            raise ValueError(f"type must match const 'polyhedron', got '{type_}'")

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        object_desc_type_3 = cls(
            material=material,
            planes=planes,
            type_=type_,
            name=name,
        )

        return object_desc_type_3

