from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.job import Job
  from ..models.jobs_progress import JobsProgress





T = TypeVar("T", bound="QueuedJobs")



@_attrs_define
class QueuedJobs:
    """ 
        Attributes:
            jobs (list[Job]): The jobs just queued, each with status `queued`. Possibly empty.
            progress (JobsProgress): How far a set of jobs got, summed over all of them.
            jobs_url (None | str): `GET` it for exactly these jobs (by `first_job` and `last_job`: a request's jobs
                are queued together, so their ids are a range of the robot's) and their overall
                `progress` as they run; null when nothing was queued.
            detail (str | Unset): Only when nothing was queued, why (a fill with nothing missing).
     """

    jobs: list[Job]
    progress: JobsProgress
    jobs_url: None | str
    detail: str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.job import Job # noqa: PLC0415
        from ..models.jobs_progress import JobsProgress # noqa: PLC0415
        jobs = []
        for jobs_item_data in self.jobs:
            jobs_item = jobs_item_data.to_dict()
            jobs.append(jobs_item)



        progress = self.progress.to_dict()

        jobs_url: None | str
        jobs_url = self.jobs_url

        detail = self.detail


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "jobs": jobs,
            "progress": progress,
            "jobs_url": jobs_url,
        })
        if detail is not UNSET:
            field_dict["detail"] = detail

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.job import Job # noqa: PLC0415
        from ..models.jobs_progress import JobsProgress # noqa: PLC0415
        d = dict(src_dict)
        jobs = []
        _jobs = d.pop("jobs")
        for jobs_item_data in (_jobs):
            jobs_item = Job.from_dict(jobs_item_data)



            jobs.append(jobs_item)


        progress = JobsProgress.from_dict(d.pop("progress"))




        def _parse_jobs_url(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        jobs_url = _parse_jobs_url(d.pop("jobs_url"))


        detail = d.pop("detail", UNSET)

        queued_jobs = cls(
            jobs=jobs,
            progress=progress,
            jobs_url=jobs_url,
            detail=detail,
        )

        return queued_jobs

