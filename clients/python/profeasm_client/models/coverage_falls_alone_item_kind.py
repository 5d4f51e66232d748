from enum import StrEnum

class CoverageFallsAloneItemKind(StrEnum):
    SINGLE = "single"
    START_SINGLE = "start_single"

    def __str__(self) -> str:
        return str(self.value)
