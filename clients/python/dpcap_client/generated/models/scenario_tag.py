from enum import StrEnum

class ScenarioTag(StrEnum):
    SCENARIO = "scenario"

    def __str__(self) -> str:
        return str(self.value)
