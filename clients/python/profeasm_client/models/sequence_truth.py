from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="SequenceTruth")



@_attrs_define
class SequenceTruth:
    """ What happened to one distinct sequence in the trials of the chosen source.

        Attributes:
            sequence (list[str]):
            runs (int): How many trials executed the sequence.
            runs_fell (int): How many of them fell.
            fell (bool): More than half of the trials fell (runs_fell > runs / 2).
            fall_fraction (float): runs_fell / runs.
            knife_edge (bool): The fall fraction is between 0.2 and 0.8, both included: the trials do not
                settle the outcome, which the model's uncertainty decides.
     """

    sequence: list[str]
    runs: int
    runs_fell: int
    fell: bool
    fall_fraction: float
    knife_edge: bool





    def to_dict(self) -> dict[str, Any]:
        sequence = self.sequence



        runs = self.runs

        runs_fell = self.runs_fell

        fell = self.fell

        fall_fraction = self.fall_fraction

        knife_edge = self.knife_edge


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sequence": sequence,
            "runs": runs,
            "runs_fell": runs_fell,
            "fell": fell,
            "fall_fraction": fall_fraction,
            "knife_edge": knife_edge,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        sequence = cast(list[str], d.pop("sequence"))


        runs = d.pop("runs")

        runs_fell = d.pop("runs_fell")

        fell = d.pop("fell")

        fall_fraction = d.pop("fall_fraction")

        knife_edge = d.pop("knife_edge")

        sequence_truth = cls(
            sequence=sequence,
            runs=runs,
            runs_fell=runs_fell,
            fell=fell,
            fall_fraction=fall_fraction,
            knife_edge=knife_edge,
        )

        return sequence_truth

