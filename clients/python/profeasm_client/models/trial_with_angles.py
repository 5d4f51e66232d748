from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.source import Source
from typing import cast
import datetime






T = TypeVar("T", bound="TrialWithAngles")



@_attrs_define
class TrialWithAngles:
    """ A trial with its body angles. It has the Trial fields plus `angle_x` and `angle_y`.

        Attributes:
            id (int):
            sequence (list[str]):
            fell (bool):
            fall_time_s (float | None): When the robot fell, in seconds from the start of the execution; null when it did
                not fall or no time was given.
            source (Source): Where a recording's or a trial's samples came from: `uploaded` by a client, or
                `simulated` by a simulation job of the service.
            seed (int | None): The seed of the iteration that simulated the trial; null for an uploaded trial.
            job_id (int | None): The `sequence` job that simulated the trial; null for an uploaded trial.
            samples (int | None): How many body-angle samples the trial holds; null when it has none.
            sample_rate_hz (float | None): The sample rate of the body angles; null when the trial has none.
            created_at (datetime.datetime): UTC with millisecond precision, such as 2024-05-01T12:34:56.789Z.
            angle_x (list[float] | None): Body angle X per sample, in radians; null when the trial has no body angles.
            angle_y (list[float] | None): Body angle Y per sample, in radians; null when the trial has no body angles.
     """

    id: int
    sequence: list[str]
    fell: bool
    fall_time_s: float | None
    source: Source
    seed: int | None
    job_id: int | None
    samples: int | None
    sample_rate_hz: float | None
    created_at: datetime.datetime
    angle_x: list[float] | None
    angle_y: list[float] | None





    def to_dict(self) -> dict[str, Any]:
        id = self.id

        sequence = self.sequence



        fell = self.fell

        fall_time_s: float | None
        fall_time_s = self.fall_time_s

        source = self.source.value

        seed: int | None
        seed = self.seed

        job_id: int | None
        job_id = self.job_id

        samples: int | None
        samples = self.samples

        sample_rate_hz: float | None
        sample_rate_hz = self.sample_rate_hz

        created_at = self.created_at.isoformat()

        angle_x: list[float] | None
        if isinstance(self.angle_x, list):
            angle_x = self.angle_x


        else:
            angle_x = self.angle_x

        angle_y: list[float] | None
        if isinstance(self.angle_y, list):
            angle_y = self.angle_y


        else:
            angle_y = self.angle_y


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "id": id,
            "sequence": sequence,
            "fell": fell,
            "fall_time_s": fall_time_s,
            "source": source,
            "seed": seed,
            "job_id": job_id,
            "samples": samples,
            "sample_rate_hz": sample_rate_hz,
            "created_at": created_at,
            "angle_x": angle_x,
            "angle_y": angle_y,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        id = d.pop("id")

        sequence = cast(list[str], d.pop("sequence"))


        fell = d.pop("fell")

        def _parse_fall_time_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        fall_time_s = _parse_fall_time_s(d.pop("fall_time_s"))


        source = Source(d.pop("source"))




        def _parse_seed(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        seed = _parse_seed(d.pop("seed"))


        def _parse_job_id(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        job_id = _parse_job_id(d.pop("job_id"))


        def _parse_samples(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        samples = _parse_samples(d.pop("samples"))


        def _parse_sample_rate_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        sample_rate_hz = _parse_sample_rate_hz(d.pop("sample_rate_hz"))


        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        def _parse_angle_x(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                angle_x_type_0 = cast(list[float], data)

                return angle_x_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        angle_x = _parse_angle_x(d.pop("angle_x"))


        def _parse_angle_y(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                angle_y_type_0 = cast(list[float], data)

                return angle_y_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        angle_y = _parse_angle_y(d.pop("angle_y"))


        trial_with_angles = cls(
            id=id,
            sequence=sequence,
            fell=fell,
            fall_time_s=fall_time_s,
            source=source,
            seed=seed,
            job_id=job_id,
            samples=samples,
            sample_rate_hz=sample_rate_hz,
            created_at=created_at,
            angle_x=angle_x,
            angle_y=angle_y,
        )

        return trial_with_angles

