from enum import StrEnum

class TrialSource(StrEnum):
    ANY = "any"
    SIMULATED = "simulated"
    UPLOADED = "uploaded"

    def __str__(self) -> str:
        return str(self.value)
