from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.fall_axis import FallAxis
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="PredictionResult")



@_attrs_define
class PredictionResult:
    """ 
        Attributes:
            sequence (list[str]):
            falls (bool): Whether a predicted body angle after the `single_{P1}` part passes
                `fallen_threshold` (on either axis with `axis: both`).
            peak_abs_angle (float): The largest |angle| of the predicted trajectory, including the `single_{P1}`
                part. With `axis: both` it is the maximum over both axes.
            first_fall_time_s (float | None): When the prediction first passes the threshold, in seconds from the first
                sample
                of `single_{P1}`. Null when the sequence does not fall.
            fall_axis (FallAxis | None): Which axis fell first (`x` on a tie). Null when the sequence does not fall.
            predicted (list[float] | Unset): Only with include_trajectories. The predicted body angle per sample, including
                `single_{P1}`. With `axis: both` this is angle Y.
            stitched (list[float] | Unset): Only with include_trajectories. The stitched recordings, with the same length as
                `predicted`. With `axis: both` this is angle Y.
            predicted_x (list[float] | Unset): Only with include_trajectories and `axis: both`. Like `predicted`, for angle
                X.
            stitched_x (list[float] | Unset): Only with include_trajectories and `axis: both`. Like `stitched`, for angle X.
     """

    sequence: list[str]
    falls: bool
    peak_abs_angle: float
    first_fall_time_s: float | None
    fall_axis: FallAxis | None
    predicted: list[float] | Unset = UNSET
    stitched: list[float] | Unset = UNSET
    predicted_x: list[float] | Unset = UNSET
    stitched_x: list[float] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        sequence = self.sequence



        falls = self.falls

        peak_abs_angle = self.peak_abs_angle

        first_fall_time_s: float | None
        first_fall_time_s = self.first_fall_time_s

        fall_axis: None | str
        if isinstance(self.fall_axis, FallAxis):
            fall_axis = self.fall_axis.value
        else:
            fall_axis = self.fall_axis

        predicted: list[float] | Unset = UNSET
        if not isinstance(self.predicted, Unset):
            predicted = self.predicted



        stitched: list[float] | Unset = UNSET
        if not isinstance(self.stitched, Unset):
            stitched = self.stitched



        predicted_x: list[float] | Unset = UNSET
        if not isinstance(self.predicted_x, Unset):
            predicted_x = self.predicted_x



        stitched_x: list[float] | Unset = UNSET
        if not isinstance(self.stitched_x, Unset):
            stitched_x = self.stitched_x




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sequence": sequence,
            "falls": falls,
            "peak_abs_angle": peak_abs_angle,
            "first_fall_time_s": first_fall_time_s,
            "fall_axis": fall_axis,
        })
        if predicted is not UNSET:
            field_dict["predicted"] = predicted
        if stitched is not UNSET:
            field_dict["stitched"] = stitched
        if predicted_x is not UNSET:
            field_dict["predicted_x"] = predicted_x
        if stitched_x is not UNSET:
            field_dict["stitched_x"] = stitched_x

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        sequence = cast(list[str], d.pop("sequence"))


        falls = d.pop("falls")

        peak_abs_angle = d.pop("peak_abs_angle")

        def _parse_first_fall_time_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        first_fall_time_s = _parse_first_fall_time_s(d.pop("first_fall_time_s"))


        def _parse_fall_axis(data: object) -> FallAxis | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                fall_axis_type_0 = FallAxis(data)



                return fall_axis_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FallAxis | None, data)

        fall_axis = _parse_fall_axis(d.pop("fall_axis"))


        predicted = cast(list[float], d.pop("predicted", UNSET))


        stitched = cast(list[float], d.pop("stitched", UNSET))


        predicted_x = cast(list[float], d.pop("predicted_x", UNSET))


        stitched_x = cast(list[float], d.pop("stitched_x", UNSET))


        prediction_result = cls(
            sequence=sequence,
            falls=falls,
            peak_abs_angle=peak_abs_angle,
            first_fall_time_s=first_fall_time_s,
            fall_axis=fall_axis,
            predicted=predicted,
            stitched=stitched,
            predicted_x=predicted_x,
            stitched_x=stitched_x,
        )

        return prediction_result

