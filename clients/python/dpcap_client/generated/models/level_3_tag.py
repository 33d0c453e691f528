from enum import StrEnum

class Level3Tag(StrEnum):
    LEVEL3 = "level3"

    def __str__(self) -> str:
        return str(self.value)
