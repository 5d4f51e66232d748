from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.repair_runs import RepairRuns





T = TypeVar("T", bound="SequenceRisk")



@_attrs_define
class SequenceRisk:
    """ 
        Attributes:
            sequence (list[str]):
            fall_fraction (float):
            knife_edge (bool):
            inertial_multiplier (float): The multiplier its held-out fold chose.
            falls (bool): Algorithm 1's bit at that multiplier.
            lanes (int):
            falling_lanes (int):
            score (float): The ensemble's score (mean over lanes of the peak's share of the threshold, capped at 2).
            first_unsafe_segment (None | str):
            p_fall (float): From a calibration fitted without this sequence's trials.
            unsure (bool):
            repair (None | RepairRuns):
     """

    sequence: list[str]
    fall_fraction: float
    knife_edge: bool
    inertial_multiplier: float
    falls: bool
    lanes: int
    falling_lanes: int
    score: float
    first_unsafe_segment: None | str
    p_fall: float
    unsure: bool
    repair: None | RepairRuns





    def to_dict(self) -> dict[str, Any]:
        from ..models.repair_runs import RepairRuns # noqa: PLC0415
        sequence = self.sequence



        fall_fraction = self.fall_fraction

        knife_edge = self.knife_edge

        inertial_multiplier = self.inertial_multiplier

        falls = self.falls

        lanes = self.lanes

        falling_lanes = self.falling_lanes

        score = self.score

        first_unsafe_segment: None | str
        first_unsafe_segment = self.first_unsafe_segment

        p_fall = self.p_fall

        unsure = self.unsure

        repair: dict[str, Any] | None
        if isinstance(self.repair, RepairRuns):
            repair = self.repair.to_dict()
        else:
            repair = self.repair


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sequence": sequence,
            "fall_fraction": fall_fraction,
            "knife_edge": knife_edge,
            "inertial_multiplier": inertial_multiplier,
            "falls": falls,
            "lanes": lanes,
            "falling_lanes": falling_lanes,
            "score": score,
            "first_unsafe_segment": first_unsafe_segment,
            "p_fall": p_fall,
            "unsure": unsure,
            "repair": repair,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.repair_runs import RepairRuns # noqa: PLC0415
        d = dict(src_dict)
        sequence = cast(list[str], d.pop("sequence"))


        fall_fraction = d.pop("fall_fraction")

        knife_edge = d.pop("knife_edge")

        inertial_multiplier = d.pop("inertial_multiplier")

        falls = d.pop("falls")

        lanes = d.pop("lanes")

        falling_lanes = d.pop("falling_lanes")

        score = d.pop("score")

        def _parse_first_unsafe_segment(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        first_unsafe_segment = _parse_first_unsafe_segment(d.pop("first_unsafe_segment"))


        p_fall = d.pop("p_fall")

        unsure = d.pop("unsure")

        def _parse_repair(data: object) -> None | RepairRuns:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                repair_type_0 = RepairRuns.from_dict(data)



                return repair_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | RepairRuns, data)

        repair = _parse_repair(d.pop("repair"))


        sequence_risk = cls(
            sequence=sequence,
            fall_fraction=fall_fraction,
            knife_edge=knife_edge,
            inertial_multiplier=inertial_multiplier,
            falls=falls,
            lanes=lanes,
            falling_lanes=falling_lanes,
            score=score,
            first_unsafe_segment=first_unsafe_segment,
            p_fall=p_fall,
            unsure=unsure,
            repair=repair,
        )

        return sequence_risk

