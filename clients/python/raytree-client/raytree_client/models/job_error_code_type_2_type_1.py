from enum import StrEnum

class JobErrorCodeType2Type1(StrEnum):
    BUDGET_EXCEEDED = "budget_exceeded"
    RENDER_FAILED = "render_failed"
    SHUTTING_DOWN = "shutting_down"
    WALL_TIME_EXCEEDED = "wall_time_exceeded"

    def __str__(self) -> str:
        return str(self.value)
