from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.interpolation_profile import InterpolationProfile
from ..models.model import Model
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.new_robot_initial_pose_type_0 import NewRobotInitialPoseType0





T = TypeVar("T", bound="NewRobot")



@_attrs_define
class NewRobot:
    """ The server treats null in `velocity_fraction` and `interpolation` like an absent field.

        Attributes:
            name (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            model (Model): The robot model. `nao-h25` and `nao-h21` have joint tables that keyframes are checked
                against, and the simulator can simulate them. `other` has neither.
            sample_rate_hz (float): The sample rate of the robot's body-angle recordings, 1 to 10000 Hz. NAO's inertial unit
                runs at 100 Hz.
            initial_pose (NewRobotInitialPoseType0 | None | Unset): Joint name → angle in radians: the pose every simulated
                execution starts from.
                Joints it does not name take their StandInit angle. Omit (or give null) for
                StandInit. Checked against the model's joint table like a keyframe's joints.
            velocity_fraction (float | Unset): The share of each joint's maximum velocity a simulated move may use. Default:
                0.7.
            interpolation (InterpolationProfile | Unset): How the simulator moves joint targets between two keyframes.
                `linear`: at constant
                speed. `minimum_jerk`: the smooth minimum-jerk profile, with zero velocity and
                acceleration at both keyframes (its least move time is 15/8 of the linear one).
     """

    name: str
    model: Model
    sample_rate_hz: float
    initial_pose: NewRobotInitialPoseType0 | None | Unset = UNSET
    velocity_fraction: float | Unset = 0.7
    interpolation: InterpolationProfile | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.new_robot_initial_pose_type_0 import NewRobotInitialPoseType0 # noqa: PLC0415
        name = self.name

        model = self.model.value

        sample_rate_hz = self.sample_rate_hz

        initial_pose: dict[str, Any] | None | Unset
        if isinstance(self.initial_pose, Unset):
            initial_pose = UNSET
        elif isinstance(self.initial_pose, NewRobotInitialPoseType0):
            initial_pose = self.initial_pose.to_dict()
        else:
            initial_pose = self.initial_pose

        velocity_fraction = self.velocity_fraction

        interpolation: str | Unset = UNSET
        if not isinstance(self.interpolation, Unset):
            interpolation = self.interpolation.value



        field_dict: dict[str, Any] = {}

        field_dict.update({
            "name": name,
            "model": model,
            "sample_rate_hz": sample_rate_hz,
        })
        if initial_pose is not UNSET:
            field_dict["initial_pose"] = initial_pose
        if velocity_fraction is not UNSET:
            field_dict["velocity_fraction"] = velocity_fraction
        if interpolation is not UNSET:
            field_dict["interpolation"] = interpolation

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.new_robot_initial_pose_type_0 import NewRobotInitialPoseType0 # noqa: PLC0415
        d = dict(src_dict)
        name = d.pop("name")

        model = Model(d.pop("model"))




        sample_rate_hz = d.pop("sample_rate_hz")

        def _parse_initial_pose(data: object) -> NewRobotInitialPoseType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                initial_pose_type_0 = NewRobotInitialPoseType0.from_dict(data)



                return initial_pose_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(NewRobotInitialPoseType0 | None | Unset, data)

        initial_pose = _parse_initial_pose(d.pop("initial_pose", UNSET))


        velocity_fraction = d.pop("velocity_fraction", UNSET)

        _interpolation = d.pop("interpolation", UNSET)
        interpolation: InterpolationProfile | Unset
        if isinstance(_interpolation,  Unset):
            interpolation = UNSET
        else:
            interpolation = InterpolationProfile(_interpolation)




        new_robot = cls(
            name=name,
            model=model,
            sample_rate_hz=sample_rate_hz,
            initial_pose=initial_pose,
            velocity_fraction=velocity_fraction,
            interpolation=interpolation,
        )

        return new_robot

