from enum import StrEnum

class FallAxis(StrEnum):
    X = "x"
    Y = "y"

    def __str__(self) -> str:
        return str(self.value)
