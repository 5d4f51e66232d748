from enum import StrEnum

class PredictionRequestMissing(StrEnum):
    FAIL = "fail"
    SIMULATE = "simulate"

    def __str__(self) -> str:
        return str(self.value)
