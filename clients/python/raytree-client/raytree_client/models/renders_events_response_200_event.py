from enum import StrEnum

class RendersEventsResponse200Event(StrEnum):
    ERROR = "error"
    PROGRESS = "progress"
    STATUS = "status"

    def __str__(self) -> str:
        return str(self.value)
