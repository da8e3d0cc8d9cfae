from enum import StrEnum

class Termination(StrEnum):
    MAX_DEPTH = "max_depth"
    MIN_WEIGHT = "min_weight"
    MISS = "miss"
    TOTAL_INTERNAL_REFLECTION = "total_internal_reflection"

    def __str__(self) -> str:
        return str(self.value)
