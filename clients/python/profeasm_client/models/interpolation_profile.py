from enum import StrEnum

class InterpolationProfile(StrEnum):
    LINEAR = "linear"
    MINIMUM_JERK = "minimum_jerk"

    def __str__(self) -> str:
        return str(self.value)
