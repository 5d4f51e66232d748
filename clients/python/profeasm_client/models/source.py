from enum import StrEnum

class Source(StrEnum):
    SIMULATED = "simulated"
    UPLOADED = "uploaded"

    def __str__(self) -> str:
        return str(self.value)
