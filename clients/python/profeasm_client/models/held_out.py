from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.evaluation_scores import EvaluationScores
  from ..models.held_out_fold import HeldOutFold





T = TypeVar("T", bound="HeldOut")



@_attrs_define
class HeldOut:
    """ A held-out calibration (`holdout_folds`).

        Attributes:
            folds (list[HeldOutFold]):
            scores (EvaluationScores): Confusion counts over the distinct sequences, with precision and recall.
            robust_scores (EvaluationScores): Confusion counts over the distinct sequences, with precision and recall.
     """

    folds: list[HeldOutFold]
    scores: EvaluationScores
    robust_scores: EvaluationScores





    def to_dict(self) -> dict[str, Any]:
        from ..models.evaluation_scores import EvaluationScores # noqa: PLC0415
        from ..models.held_out_fold import HeldOutFold # noqa: PLC0415
        folds = []
        for folds_item_data in self.folds:
            folds_item = folds_item_data.to_dict()
            folds.append(folds_item)



        scores = self.scores.to_dict()

        robust_scores = self.robust_scores.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "folds": folds,
            "scores": scores,
            "robust_scores": robust_scores,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.evaluation_scores import EvaluationScores # noqa: PLC0415
        from ..models.held_out_fold import HeldOutFold # noqa: PLC0415
        d = dict(src_dict)
        folds = []
        _folds = d.pop("folds")
        for folds_item_data in (_folds):
            folds_item = HeldOutFold.from_dict(folds_item_data)



            folds.append(folds_item)


        scores = EvaluationScores.from_dict(d.pop("scores"))




        robust_scores = EvaluationScores.from_dict(d.pop("robust_scores"))




        held_out = cls(
            folds=folds,
            scores=scores,
            robust_scores=robust_scores,
        )

        return held_out

