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

if TYPE_CHECKING:
  from ..models.storage_wait import StorageWait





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
            attempts (int): How many times storing an iteration failed (a full disk, say). A failure that may
                pass (disk full, connection lost, a lock or statement timeout, a serialization
                failure) is tried again 1, 2, 4 … s later, at most a minute apart, with the
                simulated iteration kept, while the job's lease holds and for at most the server's
                `--storage-retry-seconds` (an hour by default) from the first failure in a row;
                `waiting_for_storage` says so meanwhile. Any other failure fails the job at once.
            waiting_for_storage (None | StorageWait): While the running job's store keeps failing with an error that may
                pass: since
                when, the last error, and when it is tried next; null otherwise. The process
                running the job shows it even when the database cannot take it; another replica
                shows it once the database has it.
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
    waiting_for_storage: None | StorageWait





    def to_dict(self) -> dict[str, Any]:
        from ..models.storage_wait import StorageWait # noqa: PLC0415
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

        waiting_for_storage: dict[str, Any] | None
        if isinstance(self.waiting_for_storage, StorageWait):
            waiting_for_storage = self.waiting_for_storage.to_dict()
        else:
            waiting_for_storage = self.waiting_for_storage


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
            "waiting_for_storage": waiting_for_storage,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.storage_wait import StorageWait # noqa: PLC0415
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

        def _parse_waiting_for_storage(data: object) -> None | StorageWait:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                waiting_for_storage_type_0 = StorageWait.from_dict(data)



                return waiting_for_storage_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | StorageWait, data)

        waiting_for_storage = _parse_waiting_for_storage(d.pop("waiting_for_storage"))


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
            waiting_for_storage=waiting_for_storage,
        )

        return job

