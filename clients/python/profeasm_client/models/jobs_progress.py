from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="JobsProgress")



@_attrs_define
class JobsProgress:
    """ How far a set of jobs got, summed over all of them.

        Attributes:
            jobs (int):
            completed (int): Iterations stored.
            iterations (int): Iterations asked for.
            fraction (float): completed / iterations; 1 when there is nothing to do.
     """

    jobs: int
    completed: int
    iterations: int
    fraction: float





    def to_dict(self) -> dict[str, Any]:
        jobs = self.jobs

        completed = self.completed

        iterations = self.iterations

        fraction = self.fraction


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "jobs": jobs,
            "completed": completed,
            "iterations": iterations,
            "fraction": fraction,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        jobs = d.pop("jobs")

        completed = d.pop("completed")

        iterations = d.pop("iterations")

        fraction = d.pop("fraction")

        jobs_progress = cls(
            jobs=jobs,
            completed=completed,
            iterations=iterations,
            fraction=fraction,
        )

        return jobs_progress

