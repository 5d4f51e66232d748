from enum import StrEnum

class RepairRequestOrder(StrEnum):
    ANY = "any"
    FIXED = "fixed"

    def __str__(self) -> str:
        return str(self.value)
