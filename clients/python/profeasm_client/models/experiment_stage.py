from enum import StrEnum

class ExperimentStage(StrEnum):
    EVALUATION = "evaluation"
    FIDELITY = "fidelity"
    RECORDINGS = "recordings"
    SINGLES = "singles"
    TRIALS = "trials"

    def __str__(self) -> str:
        return str(self.value)
