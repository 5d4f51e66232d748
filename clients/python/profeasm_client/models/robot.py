from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.interpolation_profile import InterpolationProfile
from ..models.model import Model
from typing import cast
import datetime

if TYPE_CHECKING:
  from ..models.robot_initial_pose_type_0 import RobotInitialPoseType0





T = TypeVar("T", bound="Robot")



@_attrs_define
class Robot:
    """ 
        Attributes:
            name (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            model (Model): The robot model. `nao-h25` and `nao-h21` have joint tables that keyframes are checked
                against, and the simulator can simulate them. `other` has neither.
            sample_rate_hz (float):
            initial_pose (None | RobotInitialPoseType0): Joint name → angle in radians. Null means StandInit.
            velocity_fraction (float): The share of each joint's maximum velocity a simulated move may use.
            interpolation (InterpolationProfile): How the simulator moves joint targets between two keyframes. `linear`: at
                constant
                speed. `minimum_jerk`: the smooth minimum-jerk profile, with zero velocity and
                acceleration at both keyframes (its least move time is 15/8 of the linear one).
            created_at (datetime.datetime): UTC with millisecond precision, such as 2024-05-01T12:34:56.789Z.
     """

    name: str
    model: Model
    sample_rate_hz: float
    initial_pose: None | RobotInitialPoseType0
    velocity_fraction: float
    interpolation: InterpolationProfile
    created_at: datetime.datetime





    def to_dict(self) -> dict[str, Any]:
        from ..models.robot_initial_pose_type_0 import RobotInitialPoseType0 # noqa: PLC0415
        name = self.name

        model = self.model.value

        sample_rate_hz = self.sample_rate_hz

        initial_pose: dict[str, Any] | None
        if isinstance(self.initial_pose, RobotInitialPoseType0):
            initial_pose = self.initial_pose.to_dict()
        else:
            initial_pose = self.initial_pose

        velocity_fraction = self.velocity_fraction

        interpolation = self.interpolation.value

        created_at = self.created_at.isoformat()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "name": name,
            "model": model,
            "sample_rate_hz": sample_rate_hz,
            "initial_pose": initial_pose,
            "velocity_fraction": velocity_fraction,
            "interpolation": interpolation,
            "created_at": created_at,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.robot_initial_pose_type_0 import RobotInitialPoseType0 # noqa: PLC0415
        d = dict(src_dict)
        name = d.pop("name")

        model = Model(d.pop("model"))




        sample_rate_hz = d.pop("sample_rate_hz")

        def _parse_initial_pose(data: object) -> None | RobotInitialPoseType0:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                initial_pose_type_0 = RobotInitialPoseType0.from_dict(data)



                return initial_pose_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | RobotInitialPoseType0, data)

        initial_pose = _parse_initial_pose(d.pop("initial_pose"))


        velocity_fraction = d.pop("velocity_fraction")

        interpolation = InterpolationProfile(d.pop("interpolation"))




        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        robot = cls(
            name=name,
            model=model,
            sample_rate_hz=sample_rate_hz,
            initial_pose=initial_pose,
            velocity_fraction=velocity_fraction,
            interpolation=interpolation,
            created_at=created_at,
        )

        return robot

