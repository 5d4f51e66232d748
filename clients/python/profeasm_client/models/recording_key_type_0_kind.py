from enum import StrEnum

class RecordingKeyType0Kind(StrEnum):
    SINGLE = "single"
    START_SINGLE = "start_single"

    def __str__(self) -> str:
        return str(self.value)
