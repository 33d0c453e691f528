from enum import StrEnum

class SpectrumType1Kind(StrEnum):
    HARRIS = "harris"

    def __str__(self) -> str:
        return str(self.value)
