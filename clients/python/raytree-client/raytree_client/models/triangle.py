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
  from ..models.matrix_desc import MatrixDesc
  from ..models.srt_desc import SrtDesc





T = TypeVar("T", bound="Triangle")



@_attrs_define
class Triangle:
    """ 
        Attributes:
            material (str): Name of a material in `materials`.
            type_ (Literal['triangle']):
            vertices (list[list[float]]):
            name (None | str | Unset):
            transform (list[MatrixDesc | SrtDesc] | MatrixDesc | None | SrtDesc | Unset): Placed by this transform (its own
                coordinates are then object space).
     """

    material: str
    type_: Literal['triangle']
    vertices: list[list[float]]
    name: None | str | Unset = UNSET
    transform: list[MatrixDesc | SrtDesc] | MatrixDesc | None | SrtDesc | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.matrix_desc import MatrixDesc # noqa: PLC0415
        from ..models.srt_desc import SrtDesc # noqa: PLC0415
        material = self.material

        type_ = self.type_

        vertices = []
        for vertices_item_data in self.vertices:
            vertices_item = vertices_item_data


            vertices.append(vertices_item)



        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        transform: dict[str, Any] | list[dict[str, Any]] | None | Unset
        if isinstance(self.transform, Unset):
            transform = UNSET
        elif isinstance(self.transform, list):
            transform = []
            for componentsschemas_transform_desc_type_0_item_data in self.transform:
                componentsschemas_transform_desc_type_0_item: dict[str, Any]
                if isinstance(componentsschemas_transform_desc_type_0_item_data, MatrixDesc):
                    componentsschemas_transform_desc_type_0_item = componentsschemas_transform_desc_type_0_item_data.to_dict()
                else:
                    componentsschemas_transform_desc_type_0_item = componentsschemas_transform_desc_type_0_item_data.to_dict()

                transform.append(componentsschemas_transform_desc_type_0_item)


        elif isinstance(self.transform, MatrixDesc):
            transform = self.transform.to_dict()
        elif isinstance(self.transform, SrtDesc):
            transform = self.transform.to_dict()
        else:
            transform = self.transform


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "material": material,
            "type": type_,
            "vertices": vertices,
        })
        if name is not UNSET:
            field_dict["name"] = name
        if transform is not UNSET:
            field_dict["transform"] = transform

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.matrix_desc import MatrixDesc # noqa: PLC0415
        from ..models.srt_desc import SrtDesc # noqa: PLC0415
        d = dict(src_dict)
        material = d.pop("material")

        type_ = cast(Literal['triangle'] , d.pop("type"))
        if type_ != 'triangle':
            raise ValueError(f"type must match const 'triangle', got '{type_}'")

        vertices = []
        _vertices = d.pop("vertices")
        for vertices_item_data in (_vertices):
            vertices_item = cast(list[float], vertices_item_data)

            vertices.append(vertices_item)


        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        def _parse_transform(data: object) -> list[MatrixDesc | SrtDesc] | MatrixDesc | None | SrtDesc | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_transform_desc_type_0 = []
                _componentsschemas_transform_desc_type_0 = data
                for componentsschemas_transform_desc_type_0_item_data in (_componentsschemas_transform_desc_type_0):
                    def _parse_componentsschemas_transform_desc_type_0_item(data: object) -> MatrixDesc | SrtDesc:
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            componentsschemas_transform_step_desc_type_0 = MatrixDesc.from_dict(data)



                            return componentsschemas_transform_step_desc_type_0
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        if not isinstance(data, dict):
                            raise TypeError()
                        componentsschemas_transform_step_desc_type_1 = SrtDesc.from_dict(data)



                        return componentsschemas_transform_step_desc_type_1

                    componentsschemas_transform_desc_type_0_item = _parse_componentsschemas_transform_desc_type_0_item(componentsschemas_transform_desc_type_0_item_data)

                    componentsschemas_transform_desc_type_0.append(componentsschemas_transform_desc_type_0_item)

                return componentsschemas_transform_desc_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_transform_step_desc_type_0 = MatrixDesc.from_dict(data)



                return componentsschemas_transform_step_desc_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_transform_step_desc_type_1 = SrtDesc.from_dict(data)



                return componentsschemas_transform_step_desc_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[MatrixDesc | SrtDesc] | MatrixDesc | None | SrtDesc | Unset, data)

        transform = _parse_transform(d.pop("transform", UNSET))


        triangle = cls(
            material=material,
            type_=type_,
            vertices=vertices,
            name=name,
            transform=transform,
        )

        return triangle

