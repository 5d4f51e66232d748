from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="HeldOutFold")



@_attrs_define
class HeldOutFold:
    """ One fold of a held-out calibration, scored with a multiplier chosen without it.

        Attributes:
            sequences (list[list[str]]):
            chosen_inertial_multiplier (float): The multiplier the other folds chose.
            reached_target_recall (bool): Whether it reached the target recall on the other folds (if none did, the highest
                recall was taken).
            precision (float | None):
            recall (float | None):
            tp (int):
            fp (int):
            fn (int):
            tn (int):
     """

    sequences: list[list[str]]
    chosen_inertial_multiplier: float
    reached_target_recall: bool
    precision: float | None
    recall: float | None
    tp: int
    fp: int
    fn: int
    tn: int





    def to_dict(self) -> dict[str, Any]:
        sequences = []
        for sequences_item_data in self.sequences:
            sequences_item = sequences_item_data


            sequences.append(sequences_item)



        chosen_inertial_multiplier = self.chosen_inertial_multiplier

        reached_target_recall = self.reached_target_recall

        precision: float | None
        precision = self.precision

        recall: float | None
        recall = self.recall

        tp = self.tp

        fp = self.fp

        fn = self.fn

        tn = self.tn


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sequences": sequences,
            "chosen_inertial_multiplier": chosen_inertial_multiplier,
            "reached_target_recall": reached_target_recall,
            "precision": precision,
            "recall": recall,
            "tp": tp,
            "fp": fp,
            "fn": fn,
            "tn": tn,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        sequences = []
        _sequences = d.pop("sequences")
        for sequences_item_data in (_sequences):
            sequences_item = cast(list[str], sequences_item_data)

            sequences.append(sequences_item)


        chosen_inertial_multiplier = d.pop("chosen_inertial_multiplier")

        reached_target_recall = d.pop("reached_target_recall")

        def _parse_precision(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        precision = _parse_precision(d.pop("precision"))


        def _parse_recall(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        recall = _parse_recall(d.pop("recall"))


        tp = d.pop("tp")

        fp = d.pop("fp")

        fn = d.pop("fn")

        tn = d.pop("tn")

        held_out_fold = cls(
            sequences=sequences,
            chosen_inertial_multiplier=chosen_inertial_multiplier,
            reached_target_recall=reached_target_recall,
            precision=precision,
            recall=recall,
            tp=tp,
            fp=fp,
            fn=fn,
            tn=tn,
        )

        return held_out_fold

