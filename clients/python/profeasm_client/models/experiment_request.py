from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="ExperimentRequest")



@_attrs_define
class ExperimentRequest:
    """ 
        Attributes:
            labels (list[str] | Unset): The labels every sequence expresses, one primitive each, in any order. Default:
                every distinct label of the robot's primitives with keyframes.
            iterations (int | Unset): m: the iterations each recording key the sequences need is topped up to (at
                most `--max-iterations-per-key`).
                 Default: 10.
            runs (int | Unset): Seeded trials per sequence, and runs of each primitive alone. Default: 10.
            fidelity_check (bool | Unset): Re-run the trials at the 1 kHz reference to check their outcomes (30–40 times
                slower than the trials). Default: False.
            max_sequences (int | Unset): The most sequences the labels may generate (422 at `/max_sequences` beyond).
                Default: 100.
            seed (int | Unset): Every run's seed derives from it; a fresh one when absent.
     """

    labels: list[str] | Unset = UNSET
    iterations: int | Unset = 10
    runs: int | Unset = 10
    fidelity_check: bool | Unset = False
    max_sequences: int | Unset = 100
    seed: int | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        labels: list[str] | Unset = UNSET
        if not isinstance(self.labels, Unset):
            labels = self.labels



        iterations = self.iterations

        runs = self.runs

        fidelity_check = self.fidelity_check

        max_sequences = self.max_sequences

        seed = self.seed


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if labels is not UNSET:
            field_dict["labels"] = labels
        if iterations is not UNSET:
            field_dict["iterations"] = iterations
        if runs is not UNSET:
            field_dict["runs"] = runs
        if fidelity_check is not UNSET:
            field_dict["fidelity_check"] = fidelity_check
        if max_sequences is not UNSET:
            field_dict["max_sequences"] = max_sequences
        if seed is not UNSET:
            field_dict["seed"] = seed

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        labels = cast(list[str], d.pop("labels", UNSET))


        iterations = d.pop("iterations", UNSET)

        runs = d.pop("runs", UNSET)

        fidelity_check = d.pop("fidelity_check", UNSET)

        max_sequences = d.pop("max_sequences", UNSET)

        seed = d.pop("seed", UNSET)

        experiment_request = cls(
            labels=labels,
            iterations=iterations,
            runs=runs,
            fidelity_check=fidelity_check,
            max_sequences=max_sequences,
            seed=seed,
        )

        return experiment_request

