from enum import StrEnum

class UploadRecordingDelimiter(StrEnum):
    TAB = "tab"
    VALUE_0 = ","
    VALUE_1 = ";"

    def __str__(self) -> str:
        return str(self.value)
