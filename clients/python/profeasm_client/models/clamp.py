from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.clamp_reason import ClampReason






T = TypeVar("T", bound="Clamp")



@_attrs_define
class Clamp:
    """ One angle an import changed.

        Attributes:
            pose (int): Index of the pose (keyframe) in the file, from 0.
            pose_name (str):
            joint (str):
            from_ (float): The angle in the file (after unit conversion), in radians.
            to (float): The angle stored.
            reason (ClampReason): `joint_limit`: past the joint's limits on the model, set to the nearest limit.
                `hip_yaw_pitch_coupling`: RHipYawPitch set to LHipYawPitch, the same motor.
     """

    pose: int
    pose_name: str
    joint: str
    from_: float
    to: float
    reason: ClampReason





    def to_dict(self) -> dict[str, Any]:
        pose = self.pose

        pose_name = self.pose_name

        joint = self.joint

        from_ = self.from_

        to = self.to

        reason = self.reason.value


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "pose": pose,
            "pose_name": pose_name,
            "joint": joint,
            "from": from_,
            "to": to,
            "reason": reason,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        pose = d.pop("pose")

        pose_name = d.pop("pose_name")

        joint = d.pop("joint")

        from_ = d.pop("from")

        to = d.pop("to")

        reason = ClampReason(d.pop("reason"))




        clamp = cls(
            pose=pose,
            pose_name=pose_name,
            joint=joint,
            from_=from_,
            to=to,
            reason=reason,
        )

        return clamp

