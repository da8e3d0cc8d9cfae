from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.adaptive_desc import AdaptiveDesc





T = TypeVar("T", bound="RenderDesc")



@_attrs_define
class RenderDesc:
    """ 
        Attributes:
            adaptive (AdaptiveDesc | None | Unset): Supersample only where needed: every pixel corner is traced once (shared
                by the four
                pixels that meet there); a pixel is the mean of its corners unless they differ by more
                than a quarter of `threshold`, or a neighbour's by more than `threshold`; then it gets
                four more samples, and where its samples then differ by more than `threshold`, or most
                neighbours' corners do, the mean of the first `max_samples` points of its scrambled
                Sobol sequence (those four are its first). Replaces `samples`.
            max_depth (int | Unset): Deepest ray-tree level traced (primary ray = depth 0). Default: 5.
            max_rays (int | None | Unset): Most rays (of every kind) the render may cast; past it the job fails with
                `budget_exceeded`. The server's own budget (`--max-rays-per-job`) caps it.
            min_weight (float | Unset): A branch whose accumulated weight (largest channel) is below this is not traced.
                Default: 0.001.
            samples (int | Unset): Samples per pixel: 1 = the pixel centre; n > 1 = stratified jittered. A power of two
                takes the first n points of the pixel's scrambled Sobol (0,2)-sequence, stratified in
                every box of area 1/n of the pixel (one per cell of a k×k grid, one per row and per
                column of n); other squares a jittered k×k grid; other counts n-rooks. Default: 1.
            seed (int | Unset): Sampling is deterministic for a given seed. Default: 0.
            wavelengths (int | Unset): Wavelengths per sample where a spectral material (`ior` given as `cauchy` or
                `sellmeier`) refracts a ray: the ray splits into this many, one in each equal stratum
                of 380–780 nm, jittered per sample. Scenes without a spectral material ignore it. Default: 16.
     """

    adaptive: AdaptiveDesc | None | Unset = UNSET
    max_depth: int | Unset = 5
    max_rays: int | None | Unset = UNSET
    min_weight: float | Unset = 0.001
    samples: int | Unset = 1
    seed: int | Unset = 0
    wavelengths: int | Unset = 16





    def to_dict(self) -> dict[str, Any]:
        from ..models.adaptive_desc import AdaptiveDesc # noqa: PLC0415
        adaptive: dict[str, Any] | None | Unset
        if isinstance(self.adaptive, Unset):
            adaptive = UNSET
        elif isinstance(self.adaptive, AdaptiveDesc):
            adaptive = self.adaptive.to_dict()
        else:
            adaptive = self.adaptive

        max_depth = self.max_depth

        max_rays: int | None | Unset
        if isinstance(self.max_rays, Unset):
            max_rays = UNSET
        else:
            max_rays = self.max_rays

        min_weight = self.min_weight

        samples = self.samples

        seed = self.seed

        wavelengths = self.wavelengths


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if adaptive is not UNSET:
            field_dict["adaptive"] = adaptive
        if max_depth is not UNSET:
            field_dict["max_depth"] = max_depth
        if max_rays is not UNSET:
            field_dict["max_rays"] = max_rays
        if min_weight is not UNSET:
            field_dict["min_weight"] = min_weight
        if samples is not UNSET:
            field_dict["samples"] = samples
        if seed is not UNSET:
            field_dict["seed"] = seed
        if wavelengths is not UNSET:
            field_dict["wavelengths"] = wavelengths

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.adaptive_desc import AdaptiveDesc # noqa: PLC0415
        d = dict(src_dict)
        def _parse_adaptive(data: object) -> AdaptiveDesc | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                adaptive_type_0 = AdaptiveDesc.from_dict(data)



                return adaptive_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AdaptiveDesc | None | Unset, data)

        adaptive = _parse_adaptive(d.pop("adaptive", UNSET))


        max_depth = d.pop("max_depth", UNSET)

        def _parse_max_rays(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_rays = _parse_max_rays(d.pop("max_rays", UNSET))


        min_weight = d.pop("min_weight", UNSET)

        samples = d.pop("samples", UNSET)

        seed = d.pop("seed", UNSET)

        wavelengths = d.pop("wavelengths", UNSET)

        render_desc = cls(
            adaptive=adaptive,
            max_depth=max_depth,
            max_rays=max_rays,
            min_weight=min_weight,
            samples=samples,
            seed=seed,
            wavelengths=wavelengths,
        )

        return render_desc

