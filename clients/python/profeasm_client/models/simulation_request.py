from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_kind import JobKind
from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="SimulationRequest")



@_attrs_define
class SimulationRequest:
    """ Either a fill (`fill: missing`, which names no primitives) or one job (`kind` with
    exactly the fields of its kind: `primitive` for `single` and `start_single`, `from`
    and `to` for `interpolation`, `sequence` for `sequence`). The server treats null
    like an absent field.

        Attributes:
            fill (Literal['missing'] | Unset): Top up every simulatable recording key of the robot to `iterations`
                recordings, counting stored recordings and queued or running jobs.
            kind (JobKind | Unset): What a simulation job executes. `single`, `start_single` and `interpolation` record
                that recording kind (see RecordingKind); `sequence` executes a whole sequence and
                stores trials.
            primitive (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            from_ (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            to (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            sequence (list[str] | Unset): The primitives of a `sequence` job, in order. None may directly follow itself.
            iterations (int | Unset): For a job, how many iterations it runs (default 10, or 1 for `sequence`). For a
                fill, how many recordings each key is filled up to (default 10).
            seed (int | Unset): An unsigned 64-bit seed for the perturbations. The same seed gives the same
                recordings. Without it the server picks one.
     """

    fill: Literal['missing'] | Unset = UNSET
    kind: JobKind | Unset = UNSET
    primitive: str | Unset = UNSET
    from_: str | Unset = UNSET
    to: str | Unset = UNSET
    sequence: list[str] | Unset = UNSET
    iterations: int | Unset = UNSET
    seed: int | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        fill = self.fill

        kind: str | Unset = UNSET
        if not isinstance(self.kind, Unset):
            kind = self.kind.value


        primitive = self.primitive

        from_ = self.from_

        to = self.to

        sequence: list[str] | Unset = UNSET
        if not isinstance(self.sequence, Unset):
            sequence = self.sequence



        iterations = self.iterations

        seed = self.seed


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if fill is not UNSET:
            field_dict["fill"] = fill
        if kind is not UNSET:
            field_dict["kind"] = kind
        if primitive is not UNSET:
            field_dict["primitive"] = primitive
        if from_ is not UNSET:
            field_dict["from"] = from_
        if to is not UNSET:
            field_dict["to"] = to
        if sequence is not UNSET:
            field_dict["sequence"] = sequence
        if iterations is not UNSET:
            field_dict["iterations"] = iterations
        if seed is not UNSET:
            field_dict["seed"] = seed

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        fill = cast(Literal['missing'] | Unset , d.pop("fill", UNSET))
        if fill != 'missing'and not isinstance(fill, Unset):
            raise ValueError(f"fill must match const 'missing', got '{fill}'")

        _kind = d.pop("kind", UNSET)
        kind: JobKind | Unset
        if isinstance(_kind,  Unset):
            kind = UNSET
        else:
            kind = JobKind(_kind)




        primitive = d.pop("primitive", UNSET)

        from_ = d.pop("from", UNSET)

        to = d.pop("to", UNSET)

        sequence = cast(list[str], d.pop("sequence", UNSET))


        iterations = d.pop("iterations", UNSET)

        seed = d.pop("seed", UNSET)

        simulation_request = cls(
            fill=fill,
            kind=kind,
            primitive=primitive,
            from_=from_,
            to=to,
            sequence=sequence,
            iterations=iterations,
            seed=seed,
        )

        return simulation_request

