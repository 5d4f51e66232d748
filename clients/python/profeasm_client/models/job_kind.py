from enum import StrEnum

class JobKind(StrEnum):
    INTERPOLATION = "interpolation"
    SEQUENCE = "sequence"
    SINGLE = "single"
    START_SINGLE = "start_single"

    def __str__(self) -> str:
        return str(self.value)
