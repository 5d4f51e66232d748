from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.effective_params import EffectiveParams
  from ..models.recording_key_type_0 import RecordingKeyType0
  from ..models.recording_key_type_1 import RecordingKeyType1
  from ..models.repair import Repair





T = TypeVar("T", bound="RepairResponse")



@_attrs_define
class RepairResponse:
    """ 
        Attributes:
            repairs (list[Repair]): At most `k` other sequences of the task that stand, best first.
            reason (None | str): Why there are fewer than `k` repairs; null when there are `k`.
            missing (list[RecordingKeyType0 | RecordingKeyType1]): The recordings the task's candidates need that the robot
                lacks.
            labels (list[str]): The task, the sequence's labels in its order.
            calibrated (bool): Whether `p_fall` was calibrated on the robot's trials.
            candidates (int): How many candidates the task has, the sequence itself included (saturating at 2^64 − 1).
            explored (int): How many prefixes the search predicted.
            exhausted (bool): Whether the search finished, so that `repairs` are exactly the best.
            params (EffectiveParams): The parameters the prediction ran with, with the defaults filled in.
     """

    repairs: list[Repair]
    reason: None | str
    missing: list[RecordingKeyType0 | RecordingKeyType1]
    labels: list[str]
    calibrated: bool
    candidates: int
    explored: int
    exhausted: bool
    params: EffectiveParams





    def to_dict(self) -> dict[str, Any]:
        from ..models.effective_params import EffectiveParams # noqa: PLC0415
        from ..models.recording_key_type_0 import RecordingKeyType0 # noqa: PLC0415
        from ..models.recording_key_type_1 import RecordingKeyType1 # noqa: PLC0415
        from ..models.repair import Repair # noqa: PLC0415
        repairs = []
        for repairs_item_data in self.repairs:
            repairs_item = repairs_item_data.to_dict()
            repairs.append(repairs_item)



        reason: None | str
        reason = self.reason

        missing = []
        for missing_item_data in self.missing:
            missing_item: dict[str, Any]
            if isinstance(missing_item_data, RecordingKeyType0):
                missing_item = missing_item_data.to_dict()
            else:
                missing_item = missing_item_data.to_dict()

            missing.append(missing_item)



        labels = self.labels



        calibrated = self.calibrated

        candidates = self.candidates

        explored = self.explored

        exhausted = self.exhausted

        params = self.params.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "repairs": repairs,
            "reason": reason,
            "missing": missing,
            "labels": labels,
            "calibrated": calibrated,
            "candidates": candidates,
            "explored": explored,
            "exhausted": exhausted,
            "params": params,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.effective_params import EffectiveParams # noqa: PLC0415
        from ..models.recording_key_type_0 import RecordingKeyType0 # noqa: PLC0415
        from ..models.recording_key_type_1 import RecordingKeyType1 # noqa: PLC0415
        from ..models.repair import Repair # noqa: PLC0415
        d = dict(src_dict)
        repairs = []
        _repairs = d.pop("repairs")
        for repairs_item_data in (_repairs):
            repairs_item = Repair.from_dict(repairs_item_data)



            repairs.append(repairs_item)


        def _parse_reason(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        reason = _parse_reason(d.pop("reason"))


        missing = []
        _missing = d.pop("missing")
        for missing_item_data in (_missing):
            def _parse_missing_item(data: object) -> RecordingKeyType0 | RecordingKeyType1:
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_recording_key_type_0 = RecordingKeyType0.from_dict(data)



                    return componentsschemas_recording_key_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_recording_key_type_1 = RecordingKeyType1.from_dict(data)



                return componentsschemas_recording_key_type_1

            missing_item = _parse_missing_item(missing_item_data)

            missing.append(missing_item)


        labels = cast(list[str], d.pop("labels"))


        calibrated = d.pop("calibrated")

        candidates = d.pop("candidates")

        explored = d.pop("explored")

        exhausted = d.pop("exhausted")

        params = EffectiveParams.from_dict(d.pop("params"))




        repair_response = cls(
            repairs=repairs,
            reason=reason,
            missing=missing,
            labels=labels,
            calibrated=calibrated,
            candidates=candidates,
            explored=explored,
            exhausted=exhausted,
            params=params,
        )

        return repair_response

