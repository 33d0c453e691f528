from enum import StrEnum

class ObjectiveName(StrEnum):
    LEVEL1 = "level1"

    def __str__(self) -> str:
        return str(self.value)
