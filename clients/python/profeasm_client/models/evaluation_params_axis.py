from enum import StrEnum

class EvaluationParamsAxis(StrEnum):
    BOTH = "both"
    X = "x"
    Y = "y"

    def __str__(self) -> str:
        return str(self.value)
