"""User-facing errors: one line naming the file, line, key path, what was expected and what was found."""

from __future__ import annotations


class GamodelError(ValueError):
    """Base class of every error caused by a user's input.

    ``str(err)`` is a single line, e.g.
    ``models/arm.yaml:14: segments[2].length must be > 0 (got -0.4)``.
    """

    def __init__(self, message: str, file: str | None = None, line: int | None = None,
                 key: str | None = None):
        self.file, self.line, self.key, self.message = file, line, key, message
        super().__init__(self._format())

    def _format(self) -> str:
        where = ""
        if self.file:
            where = str(self.file) + (f":{self.line}" if self.line else "") + ": "
        key = f"{self.key} " if self.key else ""
        text = f"{where}{key}{self.message}"
        return " ".join(text.split())  # always one line


class ModelError(GamodelError):
    """A model YAML file is invalid."""


class InputError(GamodelError):
    """A calibration, detections, recording or other input file is invalid."""
