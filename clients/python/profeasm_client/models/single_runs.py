from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="SingleRuns")



@_attrs_define
class SingleRuns:
    """ 
        Attributes:
            primitive (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            runs_fell (int):
            runs (int):
     """

    primitive: str
    runs_fell: int
    runs: int





    def to_dict(self) -> dict[str, Any]:
        primitive = self.primitive

        runs_fell = self.runs_fell

        runs = self.runs


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "primitive": primitive,
            "runs_fell": runs_fell,
            "runs": runs,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        primitive = d.pop("primitive")

        runs_fell = d.pop("runs_fell")

        runs = d.pop("runs")

        single_runs = cls(
            primitive=primitive,
            runs_fell=runs_fell,
            runs=runs,
        )

        return single_runs

