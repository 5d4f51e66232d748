from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.model import Model
from ..models.trial_source import TrialSource
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.effective_evaluation_params import EffectiveEvaluationParams
  from ..models.evaluation_point import EvaluationPoint
  from ..models.evaluation_scores import EvaluationScores
  from ..models.experiment_figure import ExperimentFigure
  from ..models.fidelity_agreement import FidelityAgreement
  from ..models.held_out import HeldOut
  from ..models.risk_report import RiskReport
  from ..models.sequence_truth import SequenceTruth
  from ..models.single_runs import SingleRuns





T = TypeVar("T", bound="ExperimentReport")



@_attrs_define
class ExperimentReport:
    """ What an experiment found, as `profeasm experiment charades` reports one condition:
    the library's stability, the truth, and the stored evaluation (whose members are
    those of an Evaluation, its `sequences` in the order the labels generate them).

        Attributes:
            model (Model): The robot model. `nao-h25` and `nao-h21` have joint tables that keyframes are checked
                against, and the simulator can simulate them. `other` has neither.
            velocity_fraction (float):
            iterations (int): m, as asked (keys that had more iterations use them all).
            trial_runs (int): Seeded trials per sequence.
            rule (str): How the truth is decided, as a sentence.
            fidelity (FidelityAgreement | None): The reference check, with `fidelity_check` (and jobs not at the reference
                already); else null.
            paper_sweep_recommended_inertial_multiplier (float | None): The recommendation within the paper's 10–100 alone.
            singles (list[SingleRuns]): Each primitive alone.
            singles_stable (bool): No primitive fell alone in any run (the paper's premise).
            falling_sequences (int): How many sequences fell (the majority of their trials).
            falling_fraction (float):
            evaluation_id (int): The stored evaluation (`GET …/evaluations/{id}`).
            robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            source (TrialSource): Which trials an evaluation counts as the truth; `any` counts both.
            params (EffectiveEvaluationParams): The parameters of an evaluation besides the multiplier, with the defaults
                filled in.
            target_recall (float):
            sequences (list[SequenceTruth]):
            knife_edge_sequences (list[list[str]]):
            points (list[EvaluationPoint]):
            robust_points (list[EvaluationPoint]):
            recommended_inertial_multiplier (float | None):
            stitch_only (EvaluationScores): Confusion counts over the distinct sequences, with precision and recall.
            holdout (HeldOut | None):
            figures (list[ExperimentFigure]):
            seconds (float): Wall time of the orchestration.
            risk (RiskReport | Unset): The held-out probabilities of the experiment's sequences, scored against their trials
                (docs/calibration.md): each sequence predicted at its fold's multiplier, calibrated
                without its own trials.
     """

    model: Model
    velocity_fraction: float
    iterations: int
    trial_runs: int
    rule: str
    fidelity: FidelityAgreement | None
    paper_sweep_recommended_inertial_multiplier: float | None
    singles: list[SingleRuns]
    singles_stable: bool
    falling_sequences: int
    falling_fraction: float
    evaluation_id: int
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
    figures: list[ExperimentFigure]
    seconds: float
    risk: RiskReport | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.effective_evaluation_params import EffectiveEvaluationParams # noqa: PLC0415
        from ..models.evaluation_point import EvaluationPoint # noqa: PLC0415
        from ..models.evaluation_scores import EvaluationScores # noqa: PLC0415
        from ..models.experiment_figure import ExperimentFigure # noqa: PLC0415
        from ..models.fidelity_agreement import FidelityAgreement # noqa: PLC0415
        from ..models.held_out import HeldOut # noqa: PLC0415
        from ..models.risk_report import RiskReport # noqa: PLC0415
        from ..models.sequence_truth import SequenceTruth # noqa: PLC0415
        from ..models.single_runs import SingleRuns # noqa: PLC0415
        model = self.model.value

        velocity_fraction = self.velocity_fraction

        iterations = self.iterations

        trial_runs = self.trial_runs

        rule = self.rule

        fidelity: dict[str, Any] | None
        if isinstance(self.fidelity, FidelityAgreement):
            fidelity = self.fidelity.to_dict()
        else:
            fidelity = self.fidelity

        paper_sweep_recommended_inertial_multiplier: float | None
        paper_sweep_recommended_inertial_multiplier = self.paper_sweep_recommended_inertial_multiplier

        singles = []
        for singles_item_data in self.singles:
            singles_item = singles_item_data.to_dict()
            singles.append(singles_item)



        singles_stable = self.singles_stable

        falling_sequences = self.falling_sequences

        falling_fraction = self.falling_fraction

        evaluation_id = self.evaluation_id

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

        figures = []
        for figures_item_data in self.figures:
            figures_item = figures_item_data.to_dict()
            figures.append(figures_item)



        seconds = self.seconds

        risk: dict[str, Any] | Unset = UNSET
        if not isinstance(self.risk, Unset):
            risk = self.risk.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "model": model,
            "velocity_fraction": velocity_fraction,
            "iterations": iterations,
            "trial_runs": trial_runs,
            "rule": rule,
            "fidelity": fidelity,
            "paper_sweep_recommended_inertial_multiplier": paper_sweep_recommended_inertial_multiplier,
            "singles": singles,
            "singles_stable": singles_stable,
            "falling_sequences": falling_sequences,
            "falling_fraction": falling_fraction,
            "evaluation_id": evaluation_id,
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
            "figures": figures,
            "seconds": seconds,
        })
        if risk is not UNSET:
            field_dict["risk"] = risk

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.effective_evaluation_params import EffectiveEvaluationParams # noqa: PLC0415
        from ..models.evaluation_point import EvaluationPoint # noqa: PLC0415
        from ..models.evaluation_scores import EvaluationScores # noqa: PLC0415
        from ..models.experiment_figure import ExperimentFigure # noqa: PLC0415
        from ..models.fidelity_agreement import FidelityAgreement # noqa: PLC0415
        from ..models.held_out import HeldOut # noqa: PLC0415
        from ..models.risk_report import RiskReport # noqa: PLC0415
        from ..models.sequence_truth import SequenceTruth # noqa: PLC0415
        from ..models.single_runs import SingleRuns # noqa: PLC0415
        d = dict(src_dict)
        model = Model(d.pop("model"))




        velocity_fraction = d.pop("velocity_fraction")

        iterations = d.pop("iterations")

        trial_runs = d.pop("trial_runs")

        rule = d.pop("rule")

        def _parse_fidelity(data: object) -> FidelityAgreement | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                fidelity_type_0 = FidelityAgreement.from_dict(data)



                return fidelity_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FidelityAgreement | None, data)

        fidelity = _parse_fidelity(d.pop("fidelity"))


        def _parse_paper_sweep_recommended_inertial_multiplier(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        paper_sweep_recommended_inertial_multiplier = _parse_paper_sweep_recommended_inertial_multiplier(d.pop("paper_sweep_recommended_inertial_multiplier"))


        singles = []
        _singles = d.pop("singles")
        for singles_item_data in (_singles):
            singles_item = SingleRuns.from_dict(singles_item_data)



            singles.append(singles_item)


        singles_stable = d.pop("singles_stable")

        falling_sequences = d.pop("falling_sequences")

        falling_fraction = d.pop("falling_fraction")

        evaluation_id = d.pop("evaluation_id")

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


        figures = []
        _figures = d.pop("figures")
        for figures_item_data in (_figures):
            figures_item = ExperimentFigure.from_dict(figures_item_data)



            figures.append(figures_item)


        seconds = d.pop("seconds")

        _risk = d.pop("risk", UNSET)
        risk: RiskReport | Unset
        if isinstance(_risk,  Unset):
            risk = UNSET
        else:
            risk = RiskReport.from_dict(_risk)




        experiment_report = cls(
            model=model,
            velocity_fraction=velocity_fraction,
            iterations=iterations,
            trial_runs=trial_runs,
            rule=rule,
            fidelity=fidelity,
            paper_sweep_recommended_inertial_multiplier=paper_sweep_recommended_inertial_multiplier,
            singles=singles,
            singles_stable=singles_stable,
            falling_sequences=falling_sequences,
            falling_fraction=falling_fraction,
            evaluation_id=evaluation_id,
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
            figures=figures,
            seconds=seconds,
            risk=risk,
        )

        return experiment_report

