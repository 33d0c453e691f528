from enum import StrEnum

class OperabilityTag(StrEnum):
    OPERABILITY = "operability"

    def __str__(self) -> str:
        return str(self.value)
