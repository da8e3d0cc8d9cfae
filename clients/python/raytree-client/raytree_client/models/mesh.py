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
  from ..models.mesh_group_desc import MeshGroupDesc
  from ..models.srt_desc import SrtDesc





T = TypeVar("T", bound="Mesh")



@_attrs_define
class Mesh:
    """ Triangles given as arrays, or read from OBJ text (`obj`) or a file (`file`, `.obj` or
    `.ply`, resolved next to the scene file by the CLI and under `--assets` by a server).

        Attributes:
            material (str): Name of a material in `materials`.
            type_ (Literal['mesh']):
            colors (list[list[float]] | None | Unset): Per-vertex colours (linear RGB in 0..1, a PLY's red/green/blue),
                interpolated like
                normals, in place of the material's `color`.
            file (None | str | Unset):
            groups (list[MeshGroupDesc] | Unset): Runs of triangles with a material of their own (an OBJ file's `usemtl`):
                triangle
                i takes the material of the last run starting at or before it.
            name (None | str | Unset):
            normals (list[list[float]] | None | Unset): Per-vertex normals for smooth shading.
            obj (None | str | Unset):
            positions (list[list[float]] | Unset):
            transform (list[MatrixDesc | SrtDesc] | MatrixDesc | None | SrtDesc | Unset): Placed by this transform (its own
                coordinates are then object space).
            triangles (list[list[int]] | Unset):
     """

    material: str
    type_: Literal['mesh']
    colors: list[list[float]] | None | Unset = UNSET
    file: None | str | Unset = UNSET
    groups: list[MeshGroupDesc] | Unset = UNSET
    name: None | str | Unset = UNSET
    normals: list[list[float]] | None | Unset = UNSET
    obj: None | str | Unset = UNSET
    positions: list[list[float]] | Unset = UNSET
    transform: list[MatrixDesc | SrtDesc] | MatrixDesc | None | SrtDesc | Unset = UNSET
    triangles: list[list[int]] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.matrix_desc import MatrixDesc # noqa: PLC0415
        from ..models.mesh_group_desc import MeshGroupDesc # noqa: PLC0415
        from ..models.srt_desc import SrtDesc # noqa: PLC0415
        material = self.material

        type_ = self.type_

        colors: list[list[float]] | None | Unset
        if isinstance(self.colors, Unset):
            colors = UNSET
        elif isinstance(self.colors, list):
            colors = []
            for colors_type_0_item_data in self.colors:
                colors_type_0_item = colors_type_0_item_data


                colors.append(colors_type_0_item)


        else:
            colors = self.colors

        file: None | str | Unset
        if isinstance(self.file, Unset):
            file = UNSET
        else:
            file = self.file

        groups: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.groups, Unset):
            groups = []
            for groups_item_data in self.groups:
                groups_item = groups_item_data.to_dict()
                groups.append(groups_item)



        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        normals: list[list[float]] | None | Unset
        if isinstance(self.normals, Unset):
            normals = UNSET
        elif isinstance(self.normals, list):
            normals = []
            for normals_type_0_item_data in self.normals:
                normals_type_0_item = normals_type_0_item_data


                normals.append(normals_type_0_item)


        else:
            normals = self.normals

        obj: None | str | Unset
        if isinstance(self.obj, Unset):
            obj = UNSET
        else:
            obj = self.obj

        positions: list[list[float]] | Unset = UNSET
        if not isinstance(self.positions, Unset):
            positions = []
            for positions_item_data in self.positions:
                positions_item = positions_item_data


                positions.append(positions_item)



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

        triangles: list[list[int]] | Unset = UNSET
        if not isinstance(self.triangles, Unset):
            triangles = []
            for triangles_item_data in self.triangles:
                triangles_item = triangles_item_data


                triangles.append(triangles_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "material": material,
            "type": type_,
        })
        if colors is not UNSET:
            field_dict["colors"] = colors
        if file is not UNSET:
            field_dict["file"] = file
        if groups is not UNSET:
            field_dict["groups"] = groups
        if name is not UNSET:
            field_dict["name"] = name
        if normals is not UNSET:
            field_dict["normals"] = normals
        if obj is not UNSET:
            field_dict["obj"] = obj
        if positions is not UNSET:
            field_dict["positions"] = positions
        if transform is not UNSET:
            field_dict["transform"] = transform
        if triangles is not UNSET:
            field_dict["triangles"] = triangles

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.matrix_desc import MatrixDesc # noqa: PLC0415
        from ..models.mesh_group_desc import MeshGroupDesc # noqa: PLC0415
        from ..models.srt_desc import SrtDesc # noqa: PLC0415
        d = dict(src_dict)
        material = d.pop("material")

        type_ = cast(Literal['mesh'] , d.pop("type"))
        if type_ != 'mesh':
            raise ValueError(f"type must match const 'mesh', got '{type_}'")

        def _parse_colors(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                colors_type_0 = []
                _colors_type_0 = data
                for colors_type_0_item_data in (_colors_type_0):
                    colors_type_0_item = cast(list[float], colors_type_0_item_data)

                    colors_type_0.append(colors_type_0_item)

                return colors_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        colors = _parse_colors(d.pop("colors", UNSET))


        def _parse_file(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        file = _parse_file(d.pop("file", UNSET))


        _groups = d.pop("groups", UNSET)
        groups: list[MeshGroupDesc] | Unset = UNSET
        if _groups is not UNSET:
            groups = []
            for groups_item_data in _groups:
                groups_item = MeshGroupDesc.from_dict(groups_item_data)



                groups.append(groups_item)


        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        def _parse_normals(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                normals_type_0 = []
                _normals_type_0 = data
                for normals_type_0_item_data in (_normals_type_0):
                    normals_type_0_item = cast(list[float], normals_type_0_item_data)

                    normals_type_0.append(normals_type_0_item)

                return normals_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        normals = _parse_normals(d.pop("normals", UNSET))


        def _parse_obj(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        obj = _parse_obj(d.pop("obj", UNSET))


        _positions = d.pop("positions", UNSET)
        positions: list[list[float]] | Unset = UNSET
        if _positions is not UNSET:
            positions = []
            for positions_item_data in _positions:
                positions_item = cast(list[float], positions_item_data)

                positions.append(positions_item)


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


        _triangles = d.pop("triangles", UNSET)
        triangles: list[list[int]] | Unset = UNSET
        if _triangles is not UNSET:
            triangles = []
            for triangles_item_data in _triangles:
                triangles_item = cast(list[int], triangles_item_data)

                triangles.append(triangles_item)


        mesh = cls(
            material=material,
            type_=type_,
            colors=colors,
            file=file,
            groups=groups,
            name=name,
            normals=normals,
            obj=obj,
            positions=positions,
            transform=transform,
            triangles=triangles,
        )

        return mesh

