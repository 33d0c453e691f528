from enum import StrEnum

class StudyTag(StrEnum):
    STUDY = "study"

    def __str__(self) -> str:
        return str(self.value)
