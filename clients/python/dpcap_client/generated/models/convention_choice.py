from enum import StrEnum

class ConventionChoice(StrEnum):
    AUTO = "auto"
    FROM = "from"
    TOWARDS = "towards"

    def __str__(self) -> str:
        return str(self.value)
