from enum import StrEnum

class ExperimentFigureKind(StrEnum):
    FALLS = "falls"
    PRECISION_RECALL = "precision_recall"
    STANDS = "stands"

    def __str__(self) -> str:
        return str(self.value)
