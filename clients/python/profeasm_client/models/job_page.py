from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.job import Job
  from ..models.jobs_progress import JobsProgress





T = TypeVar("T", bound="JobPage")



@_attrs_define
class JobPage:
    """ 
        Attributes:
            items (list[Job]):
            next_cursor (None | str): Pass this as `cursor` to get the next page; null on the last page.
            progress (JobsProgress): How far a set of jobs got, summed over all of them.
     """

    items: list[Job]
    next_cursor: None | str
    progress: JobsProgress





    def to_dict(self) -> dict[str, Any]:
        from ..models.job import Job # noqa: PLC0415
        from ..models.jobs_progress import JobsProgress # noqa: PLC0415
        items = []
        for items_item_data in self.items:
            items_item = items_item_data.to_dict()
            items.append(items_item)



        next_cursor: None | str
        next_cursor = self.next_cursor

        progress = self.progress.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "items": items,
            "next_cursor": next_cursor,
            "progress": progress,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.job import Job # noqa: PLC0415
        from ..models.jobs_progress import JobsProgress # noqa: PLC0415
        d = dict(src_dict)
        items = []
        _items = d.pop("items")
        for items_item_data in (_items):
            items_item = Job.from_dict(items_item_data)



            items.append(items_item)


        def _parse_next_cursor(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        next_cursor = _parse_next_cursor(d.pop("next_cursor"))


        progress = JobsProgress.from_dict(d.pop("progress"))




        job_page = cls(
            items=items,
            next_cursor=next_cursor,
            progress=progress,
        )

        return job_page

