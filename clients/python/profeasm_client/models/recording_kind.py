from enum import StrEnum

class RecordingKind(StrEnum):
    INTERPOLATION = "interpolation"
    SINGLE = "single"
    START_SINGLE = "start_single"

    def __str__(self) -> str:
        return str(self.value)
