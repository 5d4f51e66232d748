from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="EvaluationScores")



@_attrs_define
class EvaluationScores:
    """ Confusion counts over the distinct sequences, with precision and recall.

        Attributes:
            precision (float | None): TP / (TP + FP); null when no sequence is predicted to fall.
            recall (float | None): TP / (TP + FN); null when no sequence fell.
            tp (int): Sequences predicted to fall that fell.
            fp (int): Sequences predicted to fall that did not fall.
            fn (int): Sequences predicted to stand that fell.
            tn (int): Sequences predicted to stand that did not fall.
     """

    precision: float | None
    recall: float | None
    tp: int
    fp: int
    fn: int
    tn: int





    def to_dict(self) -> dict[str, Any]:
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

        evaluation_scores = cls(
            precision=precision,
            recall=recall,
            tp=tp,
            fp=fp,
            fn=fn,
            tn=tn,
        )

        return evaluation_scores

