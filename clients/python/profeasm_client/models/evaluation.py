from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.trial_source import TrialSource
from typing import cast
import datetime

if TYPE_CHECKING:
  from ..models.effective_evaluation_params import EffectiveEvaluationParams
  from ..models.evaluation_point import EvaluationPoint
  from ..models.evaluation_scores import EvaluationScores
  from ..models.held_out import HeldOut
  from ..models.sequence_truth import SequenceTruth





T = TypeVar("T", bound="Evaluation")



@_attrs_define
class Evaluation:
    """ A stored evaluation of the predictions against a robot's trials.

        Attributes:
            id (int):
            created_at (datetime.datetime): UTC with millisecond precision, such as 2024-05-01T12:34:56.789Z.
            robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            source (TrialSource): Which trials an evaluation counts as the truth; `any` counts both.
            params (EffectiveEvaluationParams): The parameters of an evaluation besides the multiplier, with the defaults
                filled in.
            target_recall (float):
            sequences (list[SequenceTruth]): The truth per distinct sequence, the majority of its trials.
            knife_edge_sequences (list[list[str]]): The knife-edge sequences, in the order of `sequences`.
            points (list[EvaluationPoint]): One point per requested multiplier, in request order.
            robust_points (list[EvaluationPoint]): The same points over the sequences that are not knife-edge (empty for
                evaluations stored before it was reported).
            recommended_inertial_multiplier (float | None): The multiplier with the highest precision among the points whose
                recall is at
                least `target_recall` (the smaller one on a tie); null when none reaches it.
            stitch_only (EvaluationScores): Confusion counts over the distinct sequences, with precision and recall.
            holdout (HeldOut | None): The held-out calibration when `holdout_folds` asked for one, else null.
     """

    id: int
    created_at: datetime.datetime
    robot: str
    source: TrialSource
    params: EffectiveEvaluationParams
    target_recall: float
    sequences: list[SequenceTruth]
    knife_edge_sequences: list[list[str]]
    points: list[EvaluationPoint]
    robust_points: list[EvaluationPoint]
    recommended_inertial_multiplier: float | None
    stitch_only: EvaluationScores
    holdout: HeldOut | None





    def to_dict(self) -> dict[str, Any]:
        from ..models.effective_evaluation_params import EffectiveEvaluationParams # noqa: PLC0415
        from ..models.evaluation_point import EvaluationPoint # noqa: PLC0415
        from ..models.evaluation_scores import EvaluationScores # noqa: PLC0415
        from ..models.held_out import HeldOut # noqa: PLC0415
        from ..models.sequence_truth import SequenceTruth # noqa: PLC0415
        id = self.id

        created_at = self.created_at.isoformat()

        robot = self.robot

        source = self.source.value

        params = self.params.to_dict()

        target_recall = self.target_recall

        sequences = []
        for sequences_item_data in self.sequences:
            sequences_item = sequences_item_data.to_dict()
            sequences.append(sequences_item)



        knife_edge_sequences = []
        for knife_edge_sequences_item_data in self.knife_edge_sequences:
            knife_edge_sequences_item = knife_edge_sequences_item_data


            knife_edge_sequences.append(knife_edge_sequences_item)



        points = []
        for points_item_data in self.points:
            points_item = points_item_data.to_dict()
            points.append(points_item)



        robust_points = []
        for robust_points_item_data in self.robust_points:
            robust_points_item = robust_points_item_data.to_dict()
            robust_points.append(robust_points_item)



        recommended_inertial_multiplier: float | None
        recommended_inertial_multiplier = self.recommended_inertial_multiplier

        stitch_only = self.stitch_only.to_dict()

        holdout: dict[str, Any] | None
        if isinstance(self.holdout, HeldOut):
            holdout = self.holdout.to_dict()
        else:
            holdout = self.holdout


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "id": id,
            "created_at": created_at,
            "robot": robot,
            "source": source,
            "params": params,
            "target_recall": target_recall,
            "sequences": sequences,
            "knife_edge_sequences": knife_edge_sequences,
            "points": points,
            "robust_points": robust_points,
            "recommended_inertial_multiplier": recommended_inertial_multiplier,
            "stitch_only": stitch_only,
            "holdout": holdout,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.effective_evaluation_params import EffectiveEvaluationParams # noqa: PLC0415
        from ..models.evaluation_point import EvaluationPoint # noqa: PLC0415
        from ..models.evaluation_scores import EvaluationScores # noqa: PLC0415
        from ..models.held_out import HeldOut # noqa: PLC0415
        from ..models.sequence_truth import SequenceTruth # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        robot = d.pop("robot")

        source = TrialSource(d.pop("source"))




        params = EffectiveEvaluationParams.from_dict(d.pop("params"))




        target_recall = d.pop("target_recall")

        sequences = []
        _sequences = d.pop("sequences")
        for sequences_item_data in (_sequences):
            sequences_item = SequenceTruth.from_dict(sequences_item_data)



            sequences.append(sequences_item)


        knife_edge_sequences = []
        _knife_edge_sequences = d.pop("knife_edge_sequences")
        for knife_edge_sequences_item_data in (_knife_edge_sequences):
            knife_edge_sequences_item = cast(list[str], knife_edge_sequences_item_data)

            knife_edge_sequences.append(knife_edge_sequences_item)


        points = []
        _points = d.pop("points")
        for points_item_data in (_points):
            points_item = EvaluationPoint.from_dict(points_item_data)



            points.append(points_item)


        robust_points = []
        _robust_points = d.pop("robust_points")
        for robust_points_item_data in (_robust_points):
            robust_points_item = EvaluationPoint.from_dict(robust_points_item_data)



            robust_points.append(robust_points_item)


        def _parse_recommended_inertial_multiplier(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        recommended_inertial_multiplier = _parse_recommended_inertial_multiplier(d.pop("recommended_inertial_multiplier"))


        stitch_only = EvaluationScores.from_dict(d.pop("stitch_only"))




        def _parse_holdout(data: object) -> HeldOut | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                holdout_type_0 = HeldOut.from_dict(data)



                return holdout_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(HeldOut | None, data)

        holdout = _parse_holdout(d.pop("holdout"))


        evaluation = cls(
            id=id,
            created_at=created_at,
            robot=robot,
            source=source,
            params=params,
            target_recall=target_recall,
            sequences=sequences,
            knife_edge_sequences=knife_edge_sequences,
            points=points,
            robust_points=robust_points,
            recommended_inertial_multiplier=recommended_inertial_multiplier,
            stitch_only=stitch_only,
            holdout=holdout,
        )

        return evaluation

