from enum import StrEnum

class ObjectiveName(StrEnum):
    LEVEL1 = "level1"
    LEVEL2_SITE = "level2-site"
    LEVEL3 = "level3"
    OPERABILITY = "operability"

    def __str__(self) -> str:
        return str(self.value)
