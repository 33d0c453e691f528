from enum import StrEnum

class SpectrumType2Kind(StrEnum):
    NPD = "npd"

    def __str__(self) -> str:
        return str(self.value)
