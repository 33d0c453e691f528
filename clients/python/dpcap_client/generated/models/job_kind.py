from enum import StrEnum

class JobKind(StrEnum):
    LEVEL3 = "level3"
    OPERABILITY = "operability"
    SCENARIO = "scenario"
    STUDY = "study"
    SWEEP = "sweep"

    def __str__(self) -> str:
        return str(self.value)
