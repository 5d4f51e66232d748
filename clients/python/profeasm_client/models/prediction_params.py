from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.prediction_params_axis import PredictionParamsAxis
from ..types import UNSET, Unset






T = TypeVar("T", bound="PredictionParams")



@_attrs_define
class PredictionParams:
    """ The tunable constants of the prediction. Absent fields take the paper's defaults.

        Attributes:
            inertial_multiplier (float | Unset): inertialMultiplier, which scales the acceleration's effect on the step
                multiplier. Default: 90.0.
            fallen_threshold (float | Unset): fallenThresh. A predicted body angle whose magnitude exceeds it (in radians)
                counts as a fall. Default: 1.0.
            acc_threshold (float | Unset): accThres. Accelerations of smaller magnitude count as zero. Default: 0.005.
            step_multiplier_dec (float | Unset): stepMultiplierDec, how much the step multiplier decays at (near) zero
                acceleration. Default: 0.001.
            axis (PredictionParamsAxis | Unset): Which body angle to predict. With `both`, a sequence falls if either axis
                falls. Default: PredictionParamsAxis.Y.
     """

    inertial_multiplier: float | Unset = 90.0
    fallen_threshold: float | Unset = 1.0
    acc_threshold: float | Unset = 0.005
    step_multiplier_dec: float | Unset = 0.001
    axis: PredictionParamsAxis | Unset = PredictionParamsAxis.Y





    def to_dict(self) -> dict[str, Any]:
        inertial_multiplier = self.inertial_multiplier

        fallen_threshold = self.fallen_threshold

        acc_threshold = self.acc_threshold

        step_multiplier_dec = self.step_multiplier_dec

        axis: str | Unset = UNSET
        if not isinstance(self.axis, Unset):
            axis = self.axis.value



        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if inertial_multiplier is not UNSET:
            field_dict["inertial_multiplier"] = inertial_multiplier
        if fallen_threshold is not UNSET:
            field_dict["fallen_threshold"] = fallen_threshold
        if acc_threshold is not UNSET:
            field_dict["acc_threshold"] = acc_threshold
        if step_multiplier_dec is not UNSET:
            field_dict["step_multiplier_dec"] = step_multiplier_dec
        if axis is not UNSET:
            field_dict["axis"] = axis

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        inertial_multiplier = d.pop("inertial_multiplier", UNSET)

        fallen_threshold = d.pop("fallen_threshold", UNSET)

        acc_threshold = d.pop("acc_threshold", UNSET)

        step_multiplier_dec = d.pop("step_multiplier_dec", UNSET)

        _axis = d.pop("axis", UNSET)
        axis: PredictionParamsAxis | Unset
        if isinstance(_axis,  Unset):
            axis = UNSET
        else:
            axis = PredictionParamsAxis(_axis)




        prediction_params = cls(
            inertial_multiplier=inertial_multiplier,
            fallen_threshold=fallen_threshold,
            acc_threshold=acc_threshold,
            step_multiplier_dec=step_multiplier_dec,
            axis=axis,
        )

        return prediction_params

