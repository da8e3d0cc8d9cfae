from enum import StrEnum

class TextureKind(StrEnum):
    CHECKER = "checker"

    def __str__(self) -> str:
        return str(self.value)
