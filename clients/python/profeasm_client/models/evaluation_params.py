from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.evaluation_params_axis import EvaluationParamsAxis
from ..types import UNSET, Unset






T = TypeVar("T", bound="EvaluationParams")



@_attrs_define
class EvaluationParams:
    """ The prediction parameters of an evaluation: PredictionParams without
    `inertial_multiplier`, which an evaluation sweeps in `inertial_multipliers` (giving
    it here is 422 `invalid-input`). Absent fields take the paper's defaults.

        Attributes:
            fallen_threshold (float | Unset): fallenThresh. A predicted body angle whose magnitude exceeds it (in radians)
                counts as a fall. Default: 1.0.
            acc_threshold (float | Unset): accThres. Accelerations of smaller magnitude count as zero. Default: 0.005.
            step_multiplier_dec (float | Unset): stepMultiplierDec, how much the step multiplier decays at (near) zero
                acceleration. Default: 0.001.
            axis (EvaluationParamsAxis | Unset): Which body angle to predict. With `both`, a sequence falls if either axis
                falls. Default: EvaluationParamsAxis.Y.
     """

    fallen_threshold: float | Unset = 1.0
    acc_threshold: float | Unset = 0.005
    step_multiplier_dec: float | Unset = 0.001
    axis: EvaluationParamsAxis | Unset = EvaluationParamsAxis.Y





    def to_dict(self) -> dict[str, Any]:
        fallen_threshold = self.fallen_threshold

        acc_threshold = self.acc_threshold

        step_multiplier_dec = self.step_multiplier_dec

        axis: str | Unset = UNSET
        if not isinstance(self.axis, Unset):
            axis = self.axis.value



        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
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
        fallen_threshold = d.pop("fallen_threshold", UNSET)

        acc_threshold = d.pop("acc_threshold", UNSET)

        step_multiplier_dec = d.pop("step_multiplier_dec", UNSET)

        _axis = d.pop("axis", UNSET)
        axis: EvaluationParamsAxis | Unset
        if isinstance(_axis,  Unset):
            axis = UNSET
        else:
            axis = EvaluationParamsAxis(_axis)




        evaluation_params = cls(
            fallen_threshold=fallen_threshold,
            acc_threshold=acc_threshold,
            step_multiplier_dec=step_multiplier_dec,
            axis=axis,
        )

        return evaluation_params

