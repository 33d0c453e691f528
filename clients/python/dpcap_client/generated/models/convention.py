from enum import StrEnum

class Convention(StrEnum):
    FROM = "from"
    TOWARDS = "towards"

    def __str__(self) -> str:
        return str(self.value)
