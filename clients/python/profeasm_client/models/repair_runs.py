from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="RepairRuns")



@_attrs_define
class RepairRuns:
    """ A falling sequence's best repair (held-out calibration), executed in simulation.

        Attributes:
            sequence (list[str]):
            p_fall (float):
            runs (int):
            runs_fell (int):
     """

    sequence: list[str]
    p_fall: float
    runs: int
    runs_fell: int





    def to_dict(self) -> dict[str, Any]:
        sequence = self.sequence



        p_fall = self.p_fall

        runs = self.runs

        runs_fell = self.runs_fell


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sequence": sequence,
            "p_fall": p_fall,
            "runs": runs,
            "runs_fell": runs_fell,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        sequence = cast(list[str], d.pop("sequence"))


        p_fall = d.pop("p_fall")

        runs = d.pop("runs")

        runs_fell = d.pop("runs_fell")

        repair_runs = cls(
            sequence=sequence,
            p_fall=p_fall,
            runs=runs,
            runs_fell=runs_fell,
        )

        return repair_runs

