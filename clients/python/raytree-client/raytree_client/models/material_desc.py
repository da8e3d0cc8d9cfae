from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.cauchy import Cauchy
  from ..models.sellmeier import Sellmeier
  from ..models.texture_desc import TextureDesc





T = TypeVar("T", bound="MaterialDesc")



@_attrs_define
class MaterialDesc:
    """ 
        Attributes:
            ambient (float | Unset): Ka. Default: 0.1.
            color (list[float] | Unset): Base colour, multiplies ambient and diffuse.
            diffuse (float | Unset): Kd. Default: 0.7.
            fresnel (bool | Unset): Exact dielectric Fresnel splits Ks + Kt between reflection and transmission by angle.
                Default: False.
            ior (Cauchy | float | list[float] | Sellmeier | Unset): A number, an `[r, g, b]` triple, or a dispersion
                formula.
            shininess (float | Unset): S: Phong exponent of the highlight. Default: 50.0.
            specular (float | Unset): Ks: weight of the mirror-reflected ray and of the Phong highlight. Default: 0.0.
            texture (None | TextureDesc | Unset):
            transmission (float | Unset): Kt: weight of the refracted ray. Default: 0.0.
     """

    ambient: float | Unset = 0.1
    color: list[float] | Unset = UNSET
    diffuse: float | Unset = 0.7
    fresnel: bool | Unset = False
    ior: Cauchy | float | list[float] | Sellmeier | Unset = UNSET
    shininess: float | Unset = 50.0
    specular: float | Unset = 0.0
    texture: None | TextureDesc | Unset = UNSET
    transmission: float | Unset = 0.0





    def to_dict(self) -> dict[str, Any]:
        from ..models.cauchy import Cauchy # noqa: PLC0415
        from ..models.sellmeier import Sellmeier # noqa: PLC0415
        from ..models.texture_desc import TextureDesc # noqa: PLC0415
        ambient = self.ambient

        color: list[float] | Unset = UNSET
        if not isinstance(self.color, Unset):
            color = self.color



        diffuse = self.diffuse

        fresnel = self.fresnel

        ior: dict[str, Any] | float | list[float] | Unset
        if isinstance(self.ior, Unset):
            ior = UNSET
        elif isinstance(self.ior, list):
            ior = self.ior


        elif isinstance(self.ior, Cauchy):
            ior = self.ior.to_dict()
        elif isinstance(self.ior, Sellmeier):
            ior = self.ior.to_dict()
        else:
            ior = self.ior

        shininess = self.shininess

        specular = self.specular

        texture: dict[str, Any] | None | Unset
        if isinstance(self.texture, Unset):
            texture = UNSET
        elif isinstance(self.texture, TextureDesc):
            texture = self.texture.to_dict()
        else:
            texture = self.texture

        transmission = self.transmission


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if ambient is not UNSET:
            field_dict["ambient"] = ambient
        if color is not UNSET:
            field_dict["color"] = color
        if diffuse is not UNSET:
            field_dict["diffuse"] = diffuse
        if fresnel is not UNSET:
            field_dict["fresnel"] = fresnel
        if ior is not UNSET:
            field_dict["ior"] = ior
        if shininess is not UNSET:
            field_dict["shininess"] = shininess
        if specular is not UNSET:
            field_dict["specular"] = specular
        if texture is not UNSET:
            field_dict["texture"] = texture
        if transmission is not UNSET:
            field_dict["transmission"] = transmission

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.cauchy import Cauchy # noqa: PLC0415
        from ..models.sellmeier import Sellmeier # noqa: PLC0415
        from ..models.texture_desc import TextureDesc # noqa: PLC0415
        d = dict(src_dict)
        ambient = d.pop("ambient", UNSET)

        color = cast(list[float], d.pop("color", UNSET))


        diffuse = d.pop("diffuse", UNSET)

        fresnel = d.pop("fresnel", UNSET)

        def _parse_ior(data: object) -> Cauchy | float | list[float] | Sellmeier | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_ior_desc_type_1 = cast(list[float], data)

                return componentsschemas_ior_desc_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_spectral_ior_desc_cauchy = Cauchy.from_dict(data)



                return componentsschemas_spectral_ior_desc_cauchy
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_spectral_ior_desc_sellmeier = Sellmeier.from_dict(data)



                return componentsschemas_spectral_ior_desc_sellmeier
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Cauchy | float | list[float] | Sellmeier | Unset, data)

        ior = _parse_ior(d.pop("ior", UNSET))


        shininess = d.pop("shininess", UNSET)

        specular = d.pop("specular", UNSET)

        def _parse_texture(data: object) -> None | TextureDesc | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                texture_type_0 = TextureDesc.from_dict(data)



                return texture_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TextureDesc | Unset, data)

        texture = _parse_texture(d.pop("texture", UNSET))


        transmission = d.pop("transmission", UNSET)

        material_desc = cls(
            ambient=ambient,
            color=color,
            diffuse=diffuse,
            fresnel=fresnel,
            ior=ior,
            shininess=shininess,
            specular=specular,
            texture=texture,
            transmission=transmission,
        )

        return material_desc

