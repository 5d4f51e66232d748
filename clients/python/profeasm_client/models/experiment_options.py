from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="ExperimentOptions")



@_attrs_define
class ExperimentOptions:
    """ The request's options as resolved, defaults filled in.

        Attributes:
            labels (list[str]):
            max_sequences (int):
            iterations (int):
            runs (int):
            fidelity_check (bool):
            seed (int):
     """

    labels: list[str]
    max_sequences: int
    iterations: int
    runs: int
    fidelity_check: bool
    seed: int





    def to_dict(self) -> dict[str, Any]:
        labels = self.labels



        max_sequences = self.max_sequences

        iterations = self.iterations

        runs = self.runs

        fidelity_check = self.fidelity_check

        seed = self.seed


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "labels": labels,
            "max_sequences": max_sequences,
            "iterations": iterations,
            "runs": runs,
            "fidelity_check": fidelity_check,
            "seed": seed,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        labels = cast(list[str], d.pop("labels"))


        max_sequences = d.pop("max_sequences")

        iterations = d.pop("iterations")

        runs = d.pop("runs")

        fidelity_check = d.pop("fidelity_check")

        seed = d.pop("seed")

        experiment_options = cls(
            labels=labels,
            max_sequences=max_sequences,
            iterations=iterations,
            runs=runs,
            fidelity_check=fidelity_check,
            seed=seed,
        )

        return experiment_options

