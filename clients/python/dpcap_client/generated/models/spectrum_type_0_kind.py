from enum import StrEnum

class SpectrumType0Kind(StrEnum):
    DAVENPORT = "davenport"

    def __str__(self) -> str:
        return str(self.value)
