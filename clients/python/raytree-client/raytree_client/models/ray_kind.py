from enum import StrEnum

class RayKind(StrEnum):
    PRIMARY = "primary"
    REFLECTION = "reflection"
    REFRACTION = "refraction"

    def __str__(self) -> str:
        return str(self.value)
