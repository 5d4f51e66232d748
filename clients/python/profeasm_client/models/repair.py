from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="Repair")



@_attrs_define
class Repair:
    """ 
        Attributes:
            sequence (list[str]):
            p_fall (float): Its probability of falling, as a prediction would give it.
            peak_abs_angle (float): Largest |angle| of its predicted trajectories over the watched axes.
            margin_rad (float): `fallen_threshold` minus `peak_abs_angle` (positive: it stands).
            unsure (bool): As a prediction's `unsure`.
     """

    sequence: list[str]
    p_fall: float
    peak_abs_angle: float
    margin_rad: float
    unsure: bool





    def to_dict(self) -> dict[str, Any]:
        sequence = self.sequence



        p_fall = self.p_fall

        peak_abs_angle = self.peak_abs_angle

        margin_rad = self.margin_rad

        unsure = self.unsure


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sequence": sequence,
            "p_fall": p_fall,
            "peak_abs_angle": peak_abs_angle,
            "margin_rad": margin_rad,
            "unsure": unsure,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        sequence = cast(list[str], d.pop("sequence"))


        p_fall = d.pop("p_fall")

        peak_abs_angle = d.pop("peak_abs_angle")

        margin_rad = d.pop("margin_rad")

        unsure = d.pop("unsure")

        repair = cls(
            sequence=sequence,
            p_fall=p_fall,
            peak_abs_angle=peak_abs_angle,
            margin_rad=margin_rad,
            unsure=unsure,
        )

        return repair

