from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.experiment_stage import ExperimentStage
from ..models.job_status import JobStatus
from typing import cast
import datetime

if TYPE_CHECKING:
  from ..models.experiment_options import ExperimentOptions
  from ..models.experiment_progress import ExperimentProgress
  from ..models.experiment_report import ExperimentReport





T = TypeVar("T", bound="Experiment")



@_attrs_define
class Experiment:
    """ An experiment run on a robot's library, with its progress and, once it succeeded, its report.

        Attributes:
            id (int):
            robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            status (JobStatus): A job's life: `queued` → `running` → `succeeded` or `failed`. A queued or running
                job can become `cancelled`. A running job interrupted by a shutdown or crash goes
                back to `queued`.
            stage (ExperimentStage | None): The stage it is at, or ended at; null before it started.
            progress (ExperimentProgress): How far the stage is, in its units; `total` is 0 until the stage knows it.
            options (ExperimentOptions): The request's options as resolved, defaults filled in.
            error (None | str): Why a failed experiment failed; null otherwise.
            report (ExperimentReport | None): What it found, once it succeeded; null before and otherwise.
            created_at (datetime.datetime): UTC with millisecond precision, such as 2024-05-01T12:34:56.789Z.
            started_at (datetime.datetime | None): When its orchestration started; null before.
            finished_at (datetime.datetime | None): When it succeeded, failed or was cancelled; null before.
     """

    id: int
    robot: str
    status: JobStatus
    stage: ExperimentStage | None
    progress: ExperimentProgress
    options: ExperimentOptions
    error: None | str
    report: ExperimentReport | None
    created_at: datetime.datetime
    started_at: datetime.datetime | None
    finished_at: datetime.datetime | None





    def to_dict(self) -> dict[str, Any]:
        from ..models.experiment_options import ExperimentOptions # noqa: PLC0415
        from ..models.experiment_progress import ExperimentProgress # noqa: PLC0415
        from ..models.experiment_report import ExperimentReport # noqa: PLC0415
        id = self.id

        robot = self.robot

        status = self.status.value

        stage: None | str
        if isinstance(self.stage, ExperimentStage):
            stage = self.stage.value
        else:
            stage = self.stage

        progress = self.progress.to_dict()

        options = self.options.to_dict()

        error: None | str
        error = self.error

        report: dict[str, Any] | None
        if isinstance(self.report, ExperimentReport):
            report = self.report.to_dict()
        else:
            report = self.report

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


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "id": id,
            "robot": robot,
            "status": status,
            "stage": stage,
            "progress": progress,
            "options": options,
            "error": error,
            "report": report,
            "created_at": created_at,
            "started_at": started_at,
            "finished_at": finished_at,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.experiment_options import ExperimentOptions # noqa: PLC0415
        from ..models.experiment_progress import ExperimentProgress # noqa: PLC0415
        from ..models.experiment_report import ExperimentReport # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        robot = d.pop("robot")

        status = JobStatus(d.pop("status"))




        def _parse_stage(data: object) -> ExperimentStage | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                stage_type_0 = ExperimentStage(data)



                return stage_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ExperimentStage | None, data)

        stage = _parse_stage(d.pop("stage"))


        progress = ExperimentProgress.from_dict(d.pop("progress"))




        options = ExperimentOptions.from_dict(d.pop("options"))




        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))


        def _parse_report(data: object) -> ExperimentReport | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                report_type_0 = ExperimentReport.from_dict(data)



                return report_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ExperimentReport | None, data)

        report = _parse_report(d.pop("report"))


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


        experiment = cls(
            id=id,
            robot=robot,
            status=status,
            stage=stage,
            progress=progress,
            options=options,
            error=error,
            report=report,
            created_at=created_at,
            started_at=started_at,
            finished_at=finished_at,
        )

        return experiment

