from enum import StrEnum

class ImportReportFormat(StrEnum):
    CHOREGRAPHE_PYTHON = "choregraphe_python"
    CHOREGRAPHE_XAR = "choregraphe_xar"
    WEBOTS_MOTION = "webots_motion"

    def __str__(self) -> str:
        return str(self.value)
