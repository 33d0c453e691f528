from enum import StrEnum

class SweepTag(StrEnum):
    SWEEP = "sweep"

    def __str__(self) -> str:
        return str(self.value)
