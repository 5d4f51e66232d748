from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_kind import JobKind
from ..models.job_status import JobStatus
from typing import cast
import datetime






T = TypeVar("T", bound="Job")



@_attrs_define
class Job:
    """ 
        Attributes:
            id (int):
            robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            kind (JobKind): What a simulation job executes. `single`, `start_single` and `interpolation` record
                that recording kind (see RecordingKind); `sequence` executes a whole sequence and
                stores trials.
            primitives (list[str]): The primitives the job executes: `[P]` for `single` and `start_single`,
                `[from, to]` for `interpolation`, the whole sequence for `sequence`.
            iterations (int): How many iterations the job runs in all.
            completed (int): How many iterations are stored so far (at most `iterations`).
            progress (float): completed / iterations.
            status (JobStatus): A job's life: `queued` → `running` → `succeeded` or `failed`. A queued or running
                job can become `cancelled`. A running job interrupted by a shutdown or crash goes
                back to `queued`.
            error (None | str): Why a failed job failed; null otherwise.
            seed (int): The job's seed, from which each iteration's seed is derived. It is the
                request's `seed` read as a signed 64-bit integer (so a request seed above
                2^63 − 1 shows as negative), or for a fill a seed derived from it.
            created_at (datetime.datetime): UTC with millisecond precision, such as 2024-05-01T12:34:56.789Z.
            started_at (datetime.datetime | None): When a worker first took the job; null while it has never run.
            finished_at (datetime.datetime | None): When the job succeeded, failed or was cancelled; null before.
            attempts (int): How many times storing an iteration failed (a full disk, say). After each the job
                goes back to the queue, to be retried 1, 2, 4, 8 s later from its last stored
                iteration, with `error` saying why; the fifth failure fails the job.
     """

    id: int
    robot: str
    kind: JobKind
    primitives: list[str]
    iterations: int
    completed: int
    progress: float
    status: JobStatus
    error: None | str
    seed: int
    created_at: datetime.datetime
    started_at: datetime.datetime | None
    finished_at: datetime.datetime | None
    attempts: int





    def to_dict(self) -> dict[str, Any]:
        id = self.id

        robot = self.robot

        kind = self.kind.value

        primitives = self.primitives



        iterations = self.iterations

        completed = self.completed

        progress = self.progress

        status = self.status.value

        error: None | str
        error = self.error

        seed = self.seed

        created_at = self.created_at.isoformat()

        started_at: None | str
        if isinstance(self.started_at, datetime.datetime):
            started_at = self.started_at.isoformat()
        else:
            started_at = self.started_at

        finished_at: None | str
        if isinstance(self.finished_at, datetime.datetime):
            finished_at = self.finished_at.isoformat()
        else:
            finished_at = self.finished_at

        attempts = self.attempts


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "id": id,
            "robot": robot,
            "kind": kind,
            "primitives": primitives,
            "iterations": iterations,
            "completed": completed,
            "progress": progress,
            "status": status,
            "error": error,
            "seed": seed,
            "created_at": created_at,
            "started_at": started_at,
            "finished_at": finished_at,
            "attempts": attempts,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        id = d.pop("id")

        robot = d.pop("robot")

        kind = JobKind(d.pop("kind"))




        primitives = cast(list[str], d.pop("primitives"))


        iterations = d.pop("iterations")

        completed = d.pop("completed")

        progress = d.pop("progress")

        status = JobStatus(d.pop("status"))




        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))


        seed = d.pop("seed")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        def _parse_started_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                started_at_type_0 = datetime.datetime.fromisoformat(data)



                return started_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        started_at = _parse_started_at(d.pop("started_at"))


        def _parse_finished_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                finished_at_type_0 = datetime.datetime.fromisoformat(data)



                return finished_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))


        attempts = d.pop("attempts")

        job = cls(
            id=id,
            robot=robot,
            kind=kind,
            primitives=primitives,
            iterations=iterations,
            completed=completed,
            progress=progress,
            status=status,
            error=error,
            seed=seed,
            created_at=created_at,
            started_at=started_at,
            finished_at=finished_at,
            attempts=attempts,
        )

        return job

