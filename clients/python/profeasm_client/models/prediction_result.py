from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.fall_axis import FallAxis
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.unsafe_segment import UnsafeSegment





T = TypeVar("T", bound="PredictionResult")



@_attrs_define
class PredictionResult:
    """ Every key below unless the request's `fields` named some: then exactly those.
    docs/calibration.md says how `p_fall` and `unsure` are computed and what they scored.

        Attributes:
            sequence (list[str] | Unset):
            falls (bool | Unset): Whether a predicted body angle after the `single_{P1}` part passes
                `fallen_threshold` (on either axis with `axis: both`).
            peak_abs_angle (float | Unset): The largest |angle| of the predicted trajectory, including the `single_{P1}`
                part. With `axis: both` it is the maximum over both axes.
            first_fall_time_s (float | None | Unset): When the prediction first passes the threshold, in seconds from the
                first sample
                of `single_{P1}`. Null when the sequence does not fall.
            fall_axis (FallAxis | None | Unset): Which axis fell first (`x` on a tie). Null when the sequence does not fall.
            p_fall (float | Unset): The probability that the sequence falls, from the ensemble over every recorded
                iteration of every key and, when the robot has trials, calibrated on them. At
                least 0.001 when `falls`, at most 0.999 when not.
            calibrated (bool | Unset): Whether `p_fall` was calibrated on the robot's trials (false without any).
            fall_time_interval_s (list[float] | None | Unset): `[earliest, latest]` seconds from the start at which the
                ensemble's lanes that fall
                (Algorithm 1's included) first pass the threshold. Null when none falls.
            margin_rad (float | Unset): `fallen_threshold` minus `peak_abs_angle`: positive is room to spare.
            first_unsafe_segment (None | UnsafeSegment | Unset): Where the prediction first passes the threshold; null
                exactly when `falls` is false.
            unsure (bool | Unset): Whether the answer should not be trusted as a bit: `p_fall` lies in [0.06, 0.85],
                or between a third and two thirds of the ensemble's lanes fall.
            predicted (list[float] | Unset): Only with include_trajectories. The predicted body angle per sample, including
                `single_{P1}`. With `axis: both` this is angle Y.
            stitched (list[float] | Unset): Only with include_trajectories. The stitched recordings, with the same length as
                `predicted`. With `axis: both` this is angle Y.
            predicted_x (list[float] | Unset): Only with include_trajectories and `axis: both`. Like `predicted`, for angle
                X.
            stitched_x (list[float] | Unset): Only with include_trajectories and `axis: both`. Like `stitched`, for angle X.
     """

    sequence: list[str] | Unset = UNSET
    falls: bool | Unset = UNSET
    peak_abs_angle: float | Unset = UNSET
    first_fall_time_s: float | None | Unset = UNSET
    fall_axis: FallAxis | None | Unset = UNSET
    p_fall: float | Unset = UNSET
    calibrated: bool | Unset = UNSET
    fall_time_interval_s: list[float] | None | Unset = UNSET
    margin_rad: float | Unset = UNSET
    first_unsafe_segment: None | UnsafeSegment | Unset = UNSET
    unsure: bool | Unset = UNSET
    predicted: list[float] | Unset = UNSET
    stitched: list[float] | Unset = UNSET
    predicted_x: list[float] | Unset = UNSET
    stitched_x: list[float] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.unsafe_segment import UnsafeSegment # noqa: PLC0415
        sequence: list[str] | Unset = UNSET
        if not isinstance(self.sequence, Unset):
            sequence = self.sequence



        falls = self.falls

        peak_abs_angle = self.peak_abs_angle

        first_fall_time_s: float | None | Unset
        if isinstance(self.first_fall_time_s, Unset):
            first_fall_time_s = UNSET
        else:
            first_fall_time_s = self.first_fall_time_s

        fall_axis: None | str | Unset
        if isinstance(self.fall_axis, Unset):
            fall_axis = UNSET
        elif isinstance(self.fall_axis, FallAxis):
            fall_axis = self.fall_axis.value
        else:
            fall_axis = self.fall_axis

        p_fall = self.p_fall

        calibrated = self.calibrated

        fall_time_interval_s: list[float] | None | Unset
        if isinstance(self.fall_time_interval_s, Unset):
            fall_time_interval_s = UNSET
        elif isinstance(self.fall_time_interval_s, list):
            fall_time_interval_s = self.fall_time_interval_s


        else:
            fall_time_interval_s = self.fall_time_interval_s

        margin_rad = self.margin_rad

        first_unsafe_segment: dict[str, Any] | None | Unset
        if isinstance(self.first_unsafe_segment, Unset):
            first_unsafe_segment = UNSET
        elif isinstance(self.first_unsafe_segment, UnsafeSegment):
            first_unsafe_segment = self.first_unsafe_segment.to_dict()
        else:
            first_unsafe_segment = self.first_unsafe_segment

        unsure = self.unsure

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
        })
        if sequence is not UNSET:
            field_dict["sequence"] = sequence
        if falls is not UNSET:
            field_dict["falls"] = falls
        if peak_abs_angle is not UNSET:
            field_dict["peak_abs_angle"] = peak_abs_angle
        if first_fall_time_s is not UNSET:
            field_dict["first_fall_time_s"] = first_fall_time_s
        if fall_axis is not UNSET:
            field_dict["fall_axis"] = fall_axis
        if p_fall is not UNSET:
            field_dict["p_fall"] = p_fall
        if calibrated is not UNSET:
            field_dict["calibrated"] = calibrated
        if fall_time_interval_s is not UNSET:
            field_dict["fall_time_interval_s"] = fall_time_interval_s
        if margin_rad is not UNSET:
            field_dict["margin_rad"] = margin_rad
        if first_unsafe_segment is not UNSET:
            field_dict["first_unsafe_segment"] = first_unsafe_segment
        if unsure is not UNSET:
            field_dict["unsure"] = unsure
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
        from ..models.unsafe_segment import UnsafeSegment # noqa: PLC0415
        d = dict(src_dict)
        sequence = cast(list[str], d.pop("sequence", UNSET))


        falls = d.pop("falls", UNSET)

        peak_abs_angle = d.pop("peak_abs_angle", UNSET)

        def _parse_first_fall_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        first_fall_time_s = _parse_first_fall_time_s(d.pop("first_fall_time_s", UNSET))


        def _parse_fall_axis(data: object) -> FallAxis | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                fall_axis_type_0 = FallAxis(data)



                return fall_axis_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FallAxis | None | Unset, data)

        fall_axis = _parse_fall_axis(d.pop("fall_axis", UNSET))


        p_fall = d.pop("p_fall", UNSET)

        calibrated = d.pop("calibrated", UNSET)

        def _parse_fall_time_interval_s(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                fall_time_interval_s_type_0 = cast(list[float], data)

                return fall_time_interval_s_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        fall_time_interval_s = _parse_fall_time_interval_s(d.pop("fall_time_interval_s", UNSET))


        margin_rad = d.pop("margin_rad", UNSET)

        def _parse_first_unsafe_segment(data: object) -> None | UnsafeSegment | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                first_unsafe_segment_type_0 = UnsafeSegment.from_dict(data)



                return first_unsafe_segment_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UnsafeSegment | Unset, data)

        first_unsafe_segment = _parse_first_unsafe_segment(d.pop("first_unsafe_segment", UNSET))


        unsure = d.pop("unsure", UNSET)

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
            p_fall=p_fall,
            calibrated=calibrated,
            fall_time_interval_s=fall_time_interval_s,
            margin_rad=margin_rad,
            first_unsafe_segment=first_unsafe_segment,
            unsure=unsure,
            predicted=predicted,
            stitched=stitched,
            predicted_x=predicted_x,
            stitched_x=stitched_x,
        )

        return prediction_result

