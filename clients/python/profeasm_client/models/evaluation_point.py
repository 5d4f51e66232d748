from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="EvaluationPoint")



@_attrs_define
class EvaluationPoint:
    """ The scores of one inertial multiplier.

        Attributes:
            inertial_multiplier (float):
            precision (float | None): TP / (TP + FP); null when no sequence is predicted to fall.
            recall (float | None): TP / (TP + FN); null when no sequence fell.
            tp (int):
            fp (int):
            fn (int):
            tn (int):
     """

    inertial_multiplier: float
    precision: float | None
    recall: float | None
    tp: int
    fp: int
    fn: int
    tn: int





    def to_dict(self) -> dict[str, Any]:
        inertial_multiplier = self.inertial_multiplier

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
            "inertial_multiplier": inertial_multiplier,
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
        inertial_multiplier = d.pop("inertial_multiplier")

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

        evaluation_point = cls(
            inertial_multiplier=inertial_multiplier,
            precision=precision,
            recall=recall,
            tp=tp,
            fp=fp,
            fn=fn,
            tn=tn,
        )

        return evaluation_point

