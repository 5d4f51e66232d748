from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="SequenceAgreement")



@_attrs_define
class SequenceAgreement:
    """ 
        Attributes:
            sequence (list[str]):
            runs_fell (int):
            runs (int):
            reference_runs (int): The first of the same runs made again at the reference, as many as decided its majority.
            reference_runs_fell (int):
            same_majority (bool):
     """

    sequence: list[str]
    runs_fell: int
    runs: int
    reference_runs: int
    reference_runs_fell: int
    same_majority: bool





    def to_dict(self) -> dict[str, Any]:
        sequence = self.sequence



        runs_fell = self.runs_fell

        runs = self.runs

        reference_runs = self.reference_runs

        reference_runs_fell = self.reference_runs_fell

        same_majority = self.same_majority


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sequence": sequence,
            "runs_fell": runs_fell,
            "runs": runs,
            "reference_runs": reference_runs,
            "reference_runs_fell": reference_runs_fell,
            "same_majority": same_majority,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        sequence = cast(list[str], d.pop("sequence"))


        runs_fell = d.pop("runs_fell")

        runs = d.pop("runs")

        reference_runs = d.pop("reference_runs")

        reference_runs_fell = d.pop("reference_runs_fell")

        same_majority = d.pop("same_majority")

        sequence_agreement = cls(
            sequence=sequence,
            runs_fell=runs_fell,
            runs=runs,
            reference_runs=reference_runs,
            reference_runs_fell=reference_runs_fell,
            same_majority=same_majority,
        )

        return sequence_agreement

