from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="NewTrial")



@_attrs_define
class NewTrial:
    """ The outcome of one execution of a whole sequence.

        Attributes:
            sequence (list[str]): The executed primitives, in order. Each must be a primitive of the robot.
            fell (bool):
            fall_time_s (float | Unset): Only when `fell` is true. When the robot fell, in seconds from the start of the
                execution.
            angle_x (list[float] | Unset): Optional, with angle_y. Body angle X per sample at the robot's sample rate, in
                radians.
            angle_y (list[float] | Unset): Optional, with angle_x. Body angle Y per sample, in radians. It must have as many
                samples as angle_x.
     """

    sequence: list[str]
    fell: bool
    fall_time_s: float | Unset = UNSET
    angle_x: list[float] | Unset = UNSET
    angle_y: list[float] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        sequence = self.sequence



        fell = self.fell

        fall_time_s = self.fall_time_s

        angle_x: list[float] | Unset = UNSET
        if not isinstance(self.angle_x, Unset):
            angle_x = self.angle_x



        angle_y: list[float] | Unset = UNSET
        if not isinstance(self.angle_y, Unset):
            angle_y = self.angle_y




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sequence": sequence,
            "fell": fell,
        })
        if fall_time_s is not UNSET:
            field_dict["fall_time_s"] = fall_time_s
        if angle_x is not UNSET:
            field_dict["angle_x"] = angle_x
        if angle_y is not UNSET:
            field_dict["angle_y"] = angle_y

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        sequence = cast(list[str], d.pop("sequence"))


        fell = d.pop("fell")

        fall_time_s = d.pop("fall_time_s", UNSET)

        angle_x = cast(list[float], d.pop("angle_x", UNSET))


        angle_y = cast(list[float], d.pop("angle_y", UNSET))


        new_trial = cls(
            sequence=sequence,
            fell=fell,
            fall_time_s=fall_time_s,
            angle_x=angle_x,
            angle_y=angle_y,
        )

        return new_trial

