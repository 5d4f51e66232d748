from enum import StrEnum

class PredictionParamsAxis(StrEnum):
    BOTH = "both"
    X = "x"
    Y = "y"

    def __str__(self) -> str:
        return str(self.value)
