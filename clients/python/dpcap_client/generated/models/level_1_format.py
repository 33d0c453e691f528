from enum import StrEnum

class Level1Format(StrEnum):
    CSV = "csv"
    HTML = "html"
    JSON = "json"

    def __str__(self) -> str:
        return str(self.value)
