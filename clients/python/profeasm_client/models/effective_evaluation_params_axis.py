from enum import StrEnum

class EffectiveEvaluationParamsAxis(StrEnum):
    BOTH = "both"
    X = "x"
    Y = "y"

    def __str__(self) -> str:
        return str(self.value)
