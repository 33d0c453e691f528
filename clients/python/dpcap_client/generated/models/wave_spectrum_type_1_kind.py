from enum import StrEnum

class WaveSpectrumType1Kind(StrEnum):
    JONSWAP = "jonswap"

    def __str__(self) -> str:
        return str(self.value)
