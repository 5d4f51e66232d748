from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.keyframe_joints import KeyframeJoints





T = TypeVar("T", bound="Keyframe")



@_attrs_define
class Keyframe:
    """ A static pose, and the time to move into it from the previous pose. Joints that are
    not named keep their previous angle.

        Attributes:
            duration_s (float): Seconds. Above 0, except for the first keyframe of a primitive, where 0 means as
                fast as the robot's `velocity_fraction` allows.
            joints (KeyframeJoints): Joint name → angle in radians.
     """

    duration_s: float
    joints: KeyframeJoints





    def to_dict(self) -> dict[str, Any]:
        from ..models.keyframe_joints import KeyframeJoints # noqa: PLC0415
        duration_s = self.duration_s

        joints = self.joints.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "duration_s": duration_s,
            "joints": joints,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.keyframe_joints import KeyframeJoints # noqa: PLC0415
        d = dict(src_dict)
        duration_s = d.pop("duration_s")

        joints = KeyframeJoints.from_dict(d.pop("joints"))




        keyframe = cls(
            duration_s=duration_s,
            joints=joints,
        )

        return keyframe

