from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.evaluation_scores import EvaluationScores
  from ..models.sequence_risk import SequenceRisk
  from ..models.tally import Tally





T = TypeVar("T", bound="RiskReport")



@_attrs_define
class RiskReport:
    """ The held-out probabilities of the experiment's sequences, scored against their trials
    (docs/calibration.md): each sequence predicted at its fold's multiplier, calibrated
    without its own trials.

        Attributes:
            brier (float | None): The Brier score of `p_fall` against each sequence's fall fraction.
            scores (EvaluationScores): Confusion counts over the distinct sequences, with precision and recall.
            knife_edge (Tally):
            firm (Tally):
            repairs_standing (Tally):
            falling_without_repair (int):
            sequences (list[SequenceRisk]):
     """

    brier: float | None
    scores: EvaluationScores
    knife_edge: Tally
    firm: Tally
    repairs_standing: Tally
    falling_without_repair: int
    sequences: list[SequenceRisk]





    def to_dict(self) -> dict[str, Any]:
        from ..models.evaluation_scores import EvaluationScores # noqa: PLC0415
        from ..models.sequence_risk import SequenceRisk # noqa: PLC0415
        from ..models.tally import Tally # noqa: PLC0415
        brier: float | None
        brier = self.brier

        scores = self.scores.to_dict()

        knife_edge = self.knife_edge.to_dict()

        firm = self.firm.to_dict()

        repairs_standing = self.repairs_standing.to_dict()

        falling_without_repair = self.falling_without_repair

        sequences = []
        for sequences_item_data in self.sequences:
            sequences_item = sequences_item_data.to_dict()
            sequences.append(sequences_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "brier": brier,
            "scores": scores,
            "knife_edge": knife_edge,
            "firm": firm,
            "repairs_standing": repairs_standing,
            "falling_without_repair": falling_without_repair,
            "sequences": sequences,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.evaluation_scores import EvaluationScores # noqa: PLC0415
        from ..models.sequence_risk import SequenceRisk # noqa: PLC0415
        from ..models.tally import Tally # noqa: PLC0415
        d = dict(src_dict)
        def _parse_brier(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        brier = _parse_brier(d.pop("brier"))


        scores = EvaluationScores.from_dict(d.pop("scores"))




        knife_edge = Tally.from_dict(d.pop("knife_edge"))




        firm = Tally.from_dict(d.pop("firm"))




        repairs_standing = Tally.from_dict(d.pop("repairs_standing"))




        falling_without_repair = d.pop("falling_without_repair")

        sequences = []
        _sequences = d.pop("sequences")
        for sequences_item_data in (_sequences):
            sequences_item = SequenceRisk.from_dict(sequences_item_data)



            sequences.append(sequences_item)


        risk_report = cls(
            brier=brier,
            scores=scores,
            knife_edge=knife_edge,
            firm=firm,
            repairs_standing=repairs_standing,
            falling_without_repair=falling_without_repair,
            sequences=sequences,
        )

        return risk_report

