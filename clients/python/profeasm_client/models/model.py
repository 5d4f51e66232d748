from enum import StrEnum

class Model(StrEnum):
    NAO_H21 = "nao-h21"
    NAO_H25 = "nao-h25"
    OTHER = "other"

    def __str__(self) -> str:
        return str(self.value)
