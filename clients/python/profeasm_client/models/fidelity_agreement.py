from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.sequence_agreement import SequenceAgreement





T = TypeVar("T", bound="FidelityAgreement")



@_attrs_define
class FidelityAgreement:
    """ The trials' outcomes against the same runs (seeds, perturbation) at the reference setting.

        Attributes:
            reference_step_hz (float):
            reference_solver_iterations (int):
            runs (int):
            same_outcome_runs (int):
            same_outcome_fraction (float):
            sequences (int):
            same_majority_sequences (int):
            per_sequence (list[SequenceAgreement]):
            reference_seconds (float):
     """

    reference_step_hz: float
    reference_solver_iterations: int
    runs: int
    same_outcome_runs: int
    same_outcome_fraction: float
    sequences: int
    same_majority_sequences: int
    per_sequence: list[SequenceAgreement]
    reference_seconds: float





    def to_dict(self) -> dict[str, Any]:
        from ..models.sequence_agreement import SequenceAgreement # noqa: PLC0415
        reference_step_hz = self.reference_step_hz

        reference_solver_iterations = self.reference_solver_iterations

        runs = self.runs

        same_outcome_runs = self.same_outcome_runs

        same_outcome_fraction = self.same_outcome_fraction

        sequences = self.sequences

        same_majority_sequences = self.same_majority_sequences

        per_sequence = []
        for per_sequence_item_data in self.per_sequence:
            per_sequence_item = per_sequence_item_data.to_dict()
            per_sequence.append(per_sequence_item)



        reference_seconds = self.reference_seconds


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "reference_step_hz": reference_step_hz,
            "reference_solver_iterations": reference_solver_iterations,
            "runs": runs,
            "same_outcome_runs": same_outcome_runs,
            "same_outcome_fraction": same_outcome_fraction,
            "sequences": sequences,
            "same_majority_sequences": same_majority_sequences,
            "per_sequence": per_sequence,
            "reference_seconds": reference_seconds,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.sequence_agreement import SequenceAgreement # noqa: PLC0415
        d = dict(src_dict)
        reference_step_hz = d.pop("reference_step_hz")

        reference_solver_iterations = d.pop("reference_solver_iterations")

        runs = d.pop("runs")

        same_outcome_runs = d.pop("same_outcome_runs")

        same_outcome_fraction = d.pop("same_outcome_fraction")

        sequences = d.pop("sequences")

        same_majority_sequences = d.pop("same_majority_sequences")

        per_sequence = []
        _per_sequence = d.pop("per_sequence")
        for per_sequence_item_data in (_per_sequence):
            per_sequence_item = SequenceAgreement.from_dict(per_sequence_item_data)



            per_sequence.append(per_sequence_item)


        reference_seconds = d.pop("reference_seconds")

        fidelity_agreement = cls(
            reference_step_hz=reference_step_hz,
            reference_solver_iterations=reference_solver_iterations,
            runs=runs,
            same_outcome_runs=same_outcome_runs,
            same_outcome_fraction=same_outcome_fraction,
            sequences=sequences,
            same_majority_sequences=same_majority_sequences,
            per_sequence=per_sequence,
            reference_seconds=reference_seconds,
        )

        return fidelity_agreement

