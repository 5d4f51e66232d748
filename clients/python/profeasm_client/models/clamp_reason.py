from enum import StrEnum

class ClampReason(StrEnum):
    HIP_YAW_PITCH_COUPLING = "hip_yaw_pitch_coupling"
    JOINT_LIMIT = "joint_limit"

    def __str__(self) -> str:
        return str(self.value)
