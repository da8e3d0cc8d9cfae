from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_state import JobState
from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast
from uuid import UUID

if TYPE_CHECKING:
  from ..models.job_links import JobLinks
  from ..models.stats import Stats
  from ..models.timings import Timings
  from ..models.warning import Warning_





T = TypeVar("T", bound="Job")



@_attrs_define
class Job:
    """ What a client sees of a job at one moment (the API's `Job`, with `links` beside it).

        Attributes:
            cached (bool): Answered from the result cache (the same scene, rendered before by this renderer).
            estimated_max_rays (float): An upper bound on the rays the render casts (pixels × samples × the largest ray tree
                × rays per node): jobs under --short-job-rays wait and render in a lane of their own.
            height (int):
            id (UUID):
            links (JobLinks): Where to find the job, its image, a pixel's ray tree (fill in x and y) and its events.
            progress (float): Fraction of the image rendered, 0..1.
            stats (Stats):
            status (JobState):
            timings (Timings):
            width (int):
            error (None | str | Unset):
            error_code (Literal['budget_exceeded'] | Literal['limit_exceeded'] | Literal['render_failed'] |
                Literal['shutting_down'] | Literal['wall_time_exceeded'] | None | Unset): Why it failed (or the server stopped
                it): budget_exceeded, wall_time_exceeded,
                render_failed, shutting_down; null otherwise.
            queue_position (int | None | Unset): 1 = the next job to start in its lane (the order it would start them now:
                time waited
                over ray bound, highest first); null unless queued, and always null with --redis (one
                queue for every node's jobs).
            warnings (list[Warning_] | Unset): What the scene's readers skipped or did not use (a degenerate NFF polygon, an
                OBJ's
                texture coordinates): the scene renders without it.
     """

    cached: bool
    estimated_max_rays: float
    height: int
    id: UUID
    links: JobLinks
    progress: float
    stats: Stats
    status: JobState
    timings: Timings
    width: int
    error: None | str | Unset = UNSET
    error_code: Literal['budget_exceeded'] | Literal['limit_exceeded'] | Literal['render_failed'] | Literal['shutting_down'] | Literal['wall_time_exceeded'] | None | Unset = UNSET
    queue_position: int | None | Unset = UNSET
    warnings: list[Warning_] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.job_links import JobLinks # noqa: PLC0415
        from ..models.stats import Stats # noqa: PLC0415
        from ..models.timings import Timings # noqa: PLC0415
        from ..models.warning import Warning_ # noqa: PLC0415
        cached = self.cached

        estimated_max_rays = self.estimated_max_rays

        height = self.height

        id = str(self.id)

        links = self.links.to_dict()

        progress = self.progress

        stats = self.stats.to_dict()

        status = self.status.value

        timings = self.timings.to_dict()

        width = self.width

        error: None | str | Unset
        if isinstance(self.error, Unset):
            error = UNSET
        else:
            error = self.error

        error_code: Literal['budget_exceeded'] | Literal['limit_exceeded'] | Literal['render_failed'] | Literal['shutting_down'] | Literal['wall_time_exceeded'] | None | Unset
        if isinstance(self.error_code, Unset):
            error_code = UNSET
        else:
            error_code = self.error_code

        queue_position: int | None | Unset
        if isinstance(self.queue_position, Unset):
            queue_position = UNSET
        else:
            queue_position = self.queue_position

        warnings: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.warnings, Unset):
            warnings = []
            for warnings_item_data in self.warnings:
                warnings_item = warnings_item_data.to_dict()
                warnings.append(warnings_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "cached": cached,
            "estimated_max_rays": estimated_max_rays,
            "height": height,
            "id": id,
            "links": links,
            "progress": progress,
            "stats": stats,
            "status": status,
            "timings": timings,
            "width": width,
        })
        if error is not UNSET:
            field_dict["error"] = error
        if error_code is not UNSET:
            field_dict["error_code"] = error_code
        if queue_position is not UNSET:
            field_dict["queue_position"] = queue_position
        if warnings is not UNSET:
            field_dict["warnings"] = warnings

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.job_links import JobLinks # noqa: PLC0415
        from ..models.stats import Stats # noqa: PLC0415
        from ..models.timings import Timings # noqa: PLC0415
        from ..models.warning import Warning_ # noqa: PLC0415
        d = dict(src_dict)
        cached = d.pop("cached")

        estimated_max_rays = d.pop("estimated_max_rays")

        height = d.pop("height")

        id = UUID(d.pop("id"))




        links = JobLinks.from_dict(d.pop("links"))




        progress = d.pop("progress")

        stats = Stats.from_dict(d.pop("stats"))




        status = JobState(d.pop("status"))




        timings = Timings.from_dict(d.pop("timings"))




        width = d.pop("width")

        def _parse_error(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        error = _parse_error(d.pop("error", UNSET))


        def _parse_error_code(data: object) -> Literal['budget_exceeded'] | Literal['limit_exceeded'] | Literal['render_failed'] | Literal['shutting_down'] | Literal['wall_time_exceeded'] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            componentsschemas_error_code_type_0 = cast(Literal['budget_exceeded'] , data)
            if componentsschemas_error_code_type_0 != 'budget_exceeded':
                raise ValueError(f"/components/schemas/ErrorCode_type_0 must match const 'budget_exceeded', got '{componentsschemas_error_code_type_0}'")
            return componentsschemas_error_code_type_0
            componentsschemas_error_code_type_1 = cast(Literal['wall_time_exceeded'] , data)
            if componentsschemas_error_code_type_1 != 'wall_time_exceeded':
                raise ValueError(f"/components/schemas/ErrorCode_type_1 must match const 'wall_time_exceeded', got '{componentsschemas_error_code_type_1}'")
            return componentsschemas_error_code_type_1
            componentsschemas_error_code_type_2 = cast(Literal['render_failed'] , data)
            if componentsschemas_error_code_type_2 != 'render_failed':
                raise ValueError(f"/components/schemas/ErrorCode_type_2 must match const 'render_failed', got '{componentsschemas_error_code_type_2}'")
            return componentsschemas_error_code_type_2
            componentsschemas_error_code_type_3 = cast(Literal['shutting_down'] , data)
            if componentsschemas_error_code_type_3 != 'shutting_down':
                raise ValueError(f"/components/schemas/ErrorCode_type_3 must match const 'shutting_down', got '{componentsschemas_error_code_type_3}'")
            return componentsschemas_error_code_type_3
            componentsschemas_error_code_type_4 = cast(Literal['limit_exceeded'] , data)
            if componentsschemas_error_code_type_4 != 'limit_exceeded':
                raise ValueError(f"/components/schemas/ErrorCode_type_4 must match const 'limit_exceeded', got '{componentsschemas_error_code_type_4}'")
            return componentsschemas_error_code_type_4
            return cast(Literal['budget_exceeded'] | Literal['limit_exceeded'] | Literal['render_failed'] | Literal['shutting_down'] | Literal['wall_time_exceeded'] | None | Unset, data)

        error_code = _parse_error_code(d.pop("error_code", UNSET))


        def _parse_queue_position(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        queue_position = _parse_queue_position(d.pop("queue_position", UNSET))


        _warnings = d.pop("warnings", UNSET)
        warnings: list[Warning_] | Unset = UNSET
        if _warnings is not UNSET:
            warnings = []
            for warnings_item_data in _warnings:
                warnings_item = Warning_.from_dict(warnings_item_data)



                warnings.append(warnings_item)


        job = cls(
            cached=cached,
            estimated_max_rays=estimated_max_rays,
            height=height,
            id=id,
            links=links,
            progress=progress,
            stats=stats,
            status=status,
            timings=timings,
            width=width,
            error=error,
            error_code=error_code,
            queue_position=queue_position,
            warnings=warnings,
        )


        job.additional_properties = d
        return job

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
