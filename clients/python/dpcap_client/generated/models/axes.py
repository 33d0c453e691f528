from enum import StrEnum

class Axes(StrEnum):
    EARTH = "earth"
    VESSEL = "vessel"

    def __str__(self) -> str:
        return str(self.value)
