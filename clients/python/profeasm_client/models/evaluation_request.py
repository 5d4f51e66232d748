from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.trial_source import TrialSource
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.evaluation_params import EvaluationParams





T = TypeVar("T", bound="EvaluationRequest")



@_attrs_define
class EvaluationRequest:
    """ 
        Attributes:
            inertial_multipliers (list[float] | Unset): The inertial multipliers to score, each from 0 to 1000. The default
                is the paper's sweep.
            params (EvaluationParams | Unset): The prediction parameters of an evaluation: PredictionParams without
                `inertial_multiplier`, which an evaluation sweeps in `inertial_multipliers` (giving
                it here is 422 `invalid-input`). Absent fields take the paper's defaults.
            source (TrialSource | Unset): Which trials an evaluation counts as the truth; `any` counts both.
            target_recall (float | Unset): The recall the recommended multiplier must reach. Default: 1.0.
            holdout_folds (int | Unset): Also calibrate on held-out sequences: the sequences are dealt to this many folds
                (falling ones first, in name order, then standing ones, so every fold gets its
                share of both); for each fold the multiplier is chosen on the other folds as
                `recommended_inertial_multiplier` is (the highest recall, then precision, when
                none reaches `target_recall`) and scored on the fold. At most one fold per
                sequence (422 beyond). Absent: no held-out calibration.
     """

    inertial_multipliers: list[float] | Unset = UNSET
    params: EvaluationParams | Unset = UNSET
    source: TrialSource | Unset = UNSET
    target_recall: float | Unset = 1.0
    holdout_folds: int | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.evaluation_params import EvaluationParams # noqa: PLC0415
        inertial_multipliers: list[float] | Unset = UNSET
        if not isinstance(self.inertial_multipliers, Unset):
            inertial_multipliers = self.inertial_multipliers



        params: dict[str, Any] | Unset = UNSET
        if not isinstance(self.params, Unset):
            params = self.params.to_dict()

        source: str | Unset = UNSET
        if not isinstance(self.source, Unset):
            source = self.source.value


        target_recall = self.target_recall

        holdout_folds = self.holdout_folds


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if inertial_multipliers is not UNSET:
            field_dict["inertial_multipliers"] = inertial_multipliers
        if params is not UNSET:
            field_dict["params"] = params
        if source is not UNSET:
            field_dict["source"] = source
        if target_recall is not UNSET:
            field_dict["target_recall"] = target_recall
        if holdout_folds is not UNSET:
            field_dict["holdout_folds"] = holdout_folds

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.evaluation_params import EvaluationParams # noqa: PLC0415
        d = dict(src_dict)
        inertial_multipliers = cast(list[float], d.pop("inertial_multipliers", UNSET))


        _params = d.pop("params", UNSET)
        params: EvaluationParams | Unset
        if isinstance(_params,  Unset):
            params = UNSET
        else:
            params = EvaluationParams.from_dict(_params)




        _source = d.pop("source", UNSET)
        source: TrialSource | Unset
        if isinstance(_source,  Unset):
            source = UNSET
        else:
            source = TrialSource(_source)




        target_recall = d.pop("target_recall", UNSET)

        holdout_folds = d.pop("holdout_folds", UNSET)

        evaluation_request = cls(
            inertial_multipliers=inertial_multipliers,
            params=params,
            source=source,
            target_recall=target_recall,
            holdout_folds=holdout_folds,
        )

        return evaluation_request

