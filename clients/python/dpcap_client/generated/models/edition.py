from enum import StrEnum

class Edition(StrEnum):
    VALUE_0 = "2016"
    VALUE_1 = "2021"

    def __str__(self) -> str:
        return str(self.value)
