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
  from ..models.bounds_desc import BoundsDesc





T = TypeVar("T", bound="ObjectDescType2")



@_attrs_define
class ObjectDescType2:
    """ A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0, clipped to `bounds`.

        Attributes:
            bounds (BoundsDesc):
            coefficients (list[float]):
            material (str): Name of a material in `materials`.
            type_ (Literal['quadric']):
            name (None | str | Unset):
     """

    bounds: BoundsDesc
    coefficients: list[float]
    material: str
    type_: Literal['quadric']
    name: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.bounds_desc import BoundsDesc # noqa: PLC0415
        bounds = self.bounds.to_dict()

        coefficients = self.coefficients



        material = self.material

        type_ = self.type_

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "bounds": bounds,
            "coefficients": coefficients,
            "material": material,
            "type": type_,
        })
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.bounds_desc import BoundsDesc # noqa: PLC0415
        d = dict(src_dict)
        bounds = BoundsDesc.from_dict(d.pop("bounds"))




        coefficients = cast(list[float], d.pop("coefficients"))


        material = d.pop("material")

        type_ = cast(Literal['quadric'] , d.pop("type"))
        if type_ != 'quadric':
            raise ValueError(f"type must match const 'quadric', got '{type_}'")

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        object_desc_type_2 = cls(
            bounds=bounds,
            coefficients=coefficients,
            material=material,
            type_=type_,
            name=name,
        )

        return object_desc_type_2

