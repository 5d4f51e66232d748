from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.effective_evaluation_params_axis import EffectiveEvaluationParamsAxis






T = TypeVar("T", bound="EffectiveEvaluationParams")



@_attrs_define
class EffectiveEvaluationParams:
    """ The parameters of an evaluation besides the multiplier, with the defaults filled in.

        Attributes:
            fallen_threshold (float):
            acc_threshold (float):
            step_multiplier_dec (float):
            axis (EffectiveEvaluationParamsAxis):
     """

    fallen_threshold: float
    acc_threshold: float
    step_multiplier_dec: float
    axis: EffectiveEvaluationParamsAxis





    def to_dict(self) -> dict[str, Any]:
        fallen_threshold = self.fallen_threshold

        acc_threshold = self.acc_threshold

        step_multiplier_dec = self.step_multiplier_dec

        axis = self.axis.value


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "fallen_threshold": fallen_threshold,
            "acc_threshold": acc_threshold,
            "step_multiplier_dec": step_multiplier_dec,
            "axis": axis,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        fallen_threshold = d.pop("fallen_threshold")

        acc_threshold = d.pop("acc_threshold")

        step_multiplier_dec = d.pop("step_multiplier_dec")

        axis = EffectiveEvaluationParamsAxis(d.pop("axis"))




        effective_evaluation_params = cls(
            fallen_threshold=fallen_threshold,
            acc_threshold=acc_threshold,
            step_multiplier_dec=step_multiplier_dec,
            axis=axis,
        )

        return effective_evaluation_params

