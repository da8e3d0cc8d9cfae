from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_error_code_type_1 import JobErrorCodeType1
from ..models.job_error_code_type_2_type_1 import JobErrorCodeType2Type1
from ..models.job_error_code_type_3_type_1 import JobErrorCodeType3Type1
from ..models.job_status import JobStatus
from ..types import UNSET, Unset
from typing import cast
from uuid import UUID

if TYPE_CHECKING:
  from ..models.job_links import JobLinks
  from ..models.job_timings import JobTimings
  from ..models.stats import Stats





T = TypeVar("T", bound="Job")



@_attrs_define
class Job:
    """ 
        Attributes:
            error (None | str):
            id (UUID):
            links (JobLinks):
            progress (float):
            queue_position (int | None): 1 = next to start in its lane; null unless queued, and always null with --redis
                (one queue for every node's jobs).
            stats (Stats):
            status (JobStatus):
            timings (JobTimings):
            cached (bool | Unset): Answered from the result cache: the same scene rendered before by this renderer.
            error_code (JobErrorCodeType1 | JobErrorCodeType2Type1 | JobErrorCodeType3Type1 | None | Unset): Why the job
                failed, or why the server stopped it: budget_exceeded (more rays than render.max_rays or --max-rays-per-job),
                wall_time_exceeded (--max-render-secs), render_failed (a fault of the server), shutting_down.
            estimated_max_rays (float | Unset): An upper bound on the rays the render casts (pixels x samples x the largest
                ray tree x rays per node). Jobs under the server's --short-job-rays wait and render in a lane of their own,
                beside the long ones.
            height (int | Unset):
            width (int | Unset):
     """

    error: None | str
    id: UUID
    links: JobLinks
    progress: float
    queue_position: int | None
    stats: Stats
    status: JobStatus
    timings: JobTimings
    cached: bool | Unset = UNSET
    error_code: JobErrorCodeType1 | JobErrorCodeType2Type1 | JobErrorCodeType3Type1 | None | Unset = UNSET
    estimated_max_rays: float | Unset = UNSET
    height: int | Unset = UNSET
    width: int | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.job_links import JobLinks # noqa: PLC0415
        from ..models.job_timings import JobTimings # noqa: PLC0415
        from ..models.stats import Stats # noqa: PLC0415
        error: None | str
        error = self.error

        id = str(self.id)

        links = self.links.to_dict()

        progress = self.progress

        queue_position: int | None
        queue_position = self.queue_position

        stats = self.stats.to_dict()

        status = self.status.value

        timings = self.timings.to_dict()

        cached = self.cached

        error_code: None | str | Unset
        if isinstance(self.error_code, Unset):
            error_code = UNSET
        elif isinstance(self.error_code, JobErrorCodeType1):
            error_code = self.error_code.value
        elif isinstance(self.error_code, JobErrorCodeType2Type1):
            error_code = self.error_code.value
        elif isinstance(self.error_code, JobErrorCodeType3Type1):
            error_code = self.error_code.value
        else:
            error_code = self.error_code

        estimated_max_rays = self.estimated_max_rays

        height = self.height

        width = self.width


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "error": error,
            "id": id,
            "links": links,
            "progress": progress,
            "queue_position": queue_position,
            "stats": stats,
            "status": status,
            "timings": timings,
        })
        if cached is not UNSET:
            field_dict["cached"] = cached
        if error_code is not UNSET:
            field_dict["error_code"] = error_code
        if estimated_max_rays is not UNSET:
            field_dict["estimated_max_rays"] = estimated_max_rays
        if height is not UNSET:
            field_dict["height"] = height
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.job_links import JobLinks # noqa: PLC0415
        from ..models.job_timings import JobTimings # noqa: PLC0415
        from ..models.stats import Stats # noqa: PLC0415
        d = dict(src_dict)
        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))


        id = UUID(d.pop("id"))




        links = JobLinks.from_dict(d.pop("links"))




        progress = d.pop("progress")

        def _parse_queue_position(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        queue_position = _parse_queue_position(d.pop("queue_position"))


        stats = Stats.from_dict(d.pop("stats"))




        status = JobStatus(d.pop("status"))




        timings = JobTimings.from_dict(d.pop("timings"))




        cached = d.pop("cached", UNSET)

        def _parse_error_code(data: object) -> JobErrorCodeType1 | JobErrorCodeType2Type1 | JobErrorCodeType3Type1 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                error_code_type_1 = JobErrorCodeType1(data)



                return error_code_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, str):
                    raise TypeError()
                error_code_type_2_type_1 = JobErrorCodeType2Type1(data)



                return error_code_type_2_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, str):
                    raise TypeError()
                error_code_type_3_type_1 = JobErrorCodeType3Type1(data)



                return error_code_type_3_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JobErrorCodeType1 | JobErrorCodeType2Type1 | JobErrorCodeType3Type1 | None | Unset, data)

        error_code = _parse_error_code(d.pop("error_code", UNSET))


        estimated_max_rays = d.pop("estimated_max_rays", UNSET)

        height = d.pop("height", UNSET)

        width = d.pop("width", UNSET)

        job = cls(
            error=error,
            id=id,
            links=links,
            progress=progress,
            queue_position=queue_position,
            stats=stats,
            status=status,
            timings=timings,
            cached=cached,
            error_code=error_code,
            estimated_max_rays=estimated_max_rays,
            height=height,
            width=width,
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
