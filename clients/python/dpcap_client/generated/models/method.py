from enum import StrEnum

class Method(StrEnum):
    BISECTION = "bisection"
    GRID = "grid"

    def __str__(self) -> str:
        return str(self.value)
