from enum import StrEnum

class ActuatorType(StrEnum):
    AZIMUTH = "azimuth"
    CYCLOIDAL = "cycloidal"
    POD = "pod"
    SHAFT_LINE = "shaft_line"
    TUNNEL = "tunnel"

    def __str__(self) -> str:
        return str(self.value)
