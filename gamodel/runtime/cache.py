"""The user cache (``$GAMODEL_CACHE`` or ``~/.cache/gamodel``): generated user models, compiled C."""

from __future__ import annotations

import os
from pathlib import Path


def cache_dir() -> Path:
    """``$GAMODEL_CACHE`` or ``~/.cache/gamodel`` (created on demand)."""
    root = Path(os.environ.get("GAMODEL_CACHE") or Path.home() / ".cache" / "gamodel")
    root.mkdir(parents=True, exist_ok=True)
    return root
