"""Project scenes that write files beside themselves (``#fopen``), as POV-Ray's I/O rules let a
scene write in its own folder.  Two renders of one of them at once would read each other's
half-written file, so the tests that render them share one pytest-xdist group: one worker runs
them one after another (``make test`` runs the suite on two workers, ``--dist loadgroup``)."""
from pathlib import Path

import pytest

SAME_WORKER = pytest.mark.xdist_group("project scenes that write files")


def writes_files(scene: Path) -> bool:
    """Whether the scene opens a file (to write or read back what it wrote)."""
    return "#fopen" in scene.read_text(encoding="utf-8", errors="replace")
