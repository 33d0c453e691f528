from enum import StrEnum

class WaveSpectrumType0Kind(StrEnum):
    PIERSON_MOSKOWITZ = "pierson_moskowitz"

    def __str__(self) -> str:
        return str(self.value)
