from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.recording_kind import RecordingKind
from ..models.source import Source
from ..types import UNSET, Unset
from typing import cast
import datetime






T = TypeVar("T", bound="RecordingSummary")



@_attrs_define
class RecordingSummary:
    """ A recording without its samples. The key's fields (`kind`, and either `primitive` or
    `from`/`to`) appear at the top level.

        Attributes:
            id (int):
            kind (RecordingKind): `single`: a primitive executed from the initial pose. `start_single`: a primitive
                executed from its own first keyframe. `interpolation`: the motion from the last
                keyframe of one primitive to the first keyframe of another.
            iteration (int): The number of this recording among the iterations of its key.
            sample_rate_hz (float):
            samples (int):
            duration_s (float): (samples − 1) / sample_rate_hz.
            source (Source): Where a recording's or a trial's samples came from: `uploaded` by a client, or
                `simulated` by a simulation job of the service.
            seed (int | None): The simulation seed of a simulated recording (the seed of its iteration); null
                for an uploaded one. Simulating with the same seed gives the same samples.
            created_at (datetime.datetime): UTC with millisecond precision, such as 2024-05-01T12:34:56.789Z.
            primitive (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            from_ (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            to (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            warnings (list[str] | Unset): Only in the answer of an upload (always there, possibly empty): sentences about
                its samples, such as a primitive alone that falls.
     """

    id: int
    kind: RecordingKind
    iteration: int
    sample_rate_hz: float
    samples: int
    duration_s: float
    source: Source
    seed: int | None
    created_at: datetime.datetime
    primitive: str | Unset = UNSET
    from_: str | Unset = UNSET
    to: str | Unset = UNSET
    warnings: list[str] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        id = self.id

        kind = self.kind.value

        iteration = self.iteration

        sample_rate_hz = self.sample_rate_hz

        samples = self.samples

        duration_s = self.duration_s

        source = self.source.value

        seed: int | None
        seed = self.seed

        created_at = self.created_at.isoformat()

        primitive = self.primitive

        from_ = self.from_

        to = self.to

        warnings: list[str] | Unset = UNSET
        if not isinstance(self.warnings, Unset):
            warnings = self.warnings




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "id": id,
            "kind": kind,
            "iteration": iteration,
            "sample_rate_hz": sample_rate_hz,
            "samples": samples,
            "duration_s": duration_s,
            "source": source,
            "seed": seed,
            "created_at": created_at,
        })
        if primitive is not UNSET:
            field_dict["primitive"] = primitive
        if from_ is not UNSET:
            field_dict["from"] = from_
        if to is not UNSET:
            field_dict["to"] = to
        if warnings is not UNSET:
            field_dict["warnings"] = warnings

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        id = d.pop("id")

        kind = RecordingKind(d.pop("kind"))




        iteration = d.pop("iteration")

        sample_rate_hz = d.pop("sample_rate_hz")

        samples = d.pop("samples")

        duration_s = d.pop("duration_s")

        source = Source(d.pop("source"))




        def _parse_seed(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        seed = _parse_seed(d.pop("seed"))


        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        primitive = d.pop("primitive", UNSET)

        from_ = d.pop("from", UNSET)

        to = d.pop("to", UNSET)

        warnings = cast(list[str], d.pop("warnings", UNSET))


        recording_summary = cls(
            id=id,
            kind=kind,
            iteration=iteration,
            sample_rate_hz=sample_rate_hz,
            samples=samples,
            duration_s=duration_s,
            source=source,
            seed=seed,
            created_at=created_at,
            primitive=primitive,
            from_=from_,
            to=to,
            warnings=warnings,
        )

        return recording_summary

