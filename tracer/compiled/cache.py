"""The per-user cache directory of povc (created owner-only): never a shared, writable place."""
import os
from pathlib import Path


def cache_dir() -> Path:
    """``$XDG_CACHE_HOME/povc`` or ``~/.cache/povc``, created with mode 0700."""
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "povc"
    base.mkdir(mode=0o700, parents=True, exist_ok=True)
    return base
