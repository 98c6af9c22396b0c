"""POV-Ray's end-of-render statistics (compare/render_stats.py) and the progress display."""
import fcntl
import os
import pty
import re
import struct
import subprocess
import sys
import termios
from pathlib import Path

import pytest

from compare.options import parse
from compare.render_stats import duration, parser_block, render_block

ROOT = Path(__file__).resolve().parent.parent
SCENE = ROOT / "scenes" / "96_alpha.pov"
ENV = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])))


def _povc(*args, stderr=subprocess.PIPE):
    return subprocess.run([sys.executable, "-m", "compare.cli", *args], cwd=ROOT, env=ENV, text=True,
                          stdout=subprocess.PIPE, stderr=stderr, timeout=300)


def _shape(line: str) -> str:
    """A statistics line with its numbers blanked: the layout alone."""
    return re.sub(r"\d", "9", line)


def test_layout_is_povrays(povray, tmp_path):
    """The lines povc prints have POV-Ray's columns (numbers aside)."""
    ref = subprocess.run([povray.exe, f"+I{SCENE}", "+W64", "+H48", "-D", "-F", "+A0.3"], cwd=tmp_path,
                         capture_output=True, text=True, env={**os.environ, "HOME": str(tmp_path)}, timeout=300)
    ours = _povc(str(SCENE), "+W64", "+H48", "-F", "+A0.3")
    assert ours.returncode == 0, ours.stderr
    theirs = {_shape(line) for line in ref.stdout.splitlines() + ref.stderr.splitlines()}
    mine = [line for line in ours.stderr.splitlines() if line.strip()]
    for start in ("Render Statistics", "Image Resolution", "Pixels:", "Render Time:", "  Photon Time:",
                  "  Radiosity Time:", "  Trace Time:", "Parser Time", "  Parse Time:"):
        line = next(m for m in mine if m.startswith(start))
        assert _shape(line) in theirs, line
    assert "Image Resolution 64 x 48" in mine
    assert any(m.startswith("Pixels:") and " 3072 " in m for m in mine)


def test_duration_and_blocks():
    assert duration("Trace Time", 3723.4567) == "  Trace Time:       1 hours  2 minutes  3 seconds (3723.457 seconds)"
    assert "Parse Time:       0 hours  0 minutes  0 seconds (0.250 seconds)" in parser_block(0.25)
    text = render_block({"seconds": 5.0, "rays": 123, "workers": 2, "samples": 300, "photon_seconds": 1.5},
                        20, 10)
    assert "Pixels:              200   Samples:             300   Smpls/Pxl: 1.50" in text
    assert duration("Photon Time", 1.5) in text and "  Radiosity Time:   No radiosity" in text
    assert duration("Trace Time", 3.5) in text and "using 2 thread(s)" in text
    assert "123" in text and "shadow rays included" in text      # povc's count, said to be povc's


def test_statistics_switches():
    """Printed when povc is run as povray is; -GS (and -GA) turn them off, +GS on for povc render."""
    plain = _povc(str(SCENE), "+W16", "+H12", "-F")
    assert "Render Statistics" in plain.stderr and "Parser Time" in plain.stderr
    assert "Render Statistics" not in _povc(str(SCENE), "+W16", "+H12", "-F", "-GS").stderr
    assert "Render Statistics" not in _povc(str(SCENE), "+W16", "+H12", "-F", "-GA").stderr
    assert "Render Statistics" not in _povc("render", str(SCENE), "+W16", "+H12", "-F").stderr
    assert "Render Statistics" in _povc("render", str(SCENE), "+W16", "+H12", "-F", "+GS").stderr
    assert parse(["Statistic_Console=off"]).statistics is False and parse([]).statistics is None
    assert parse(["-V"]).verbose is False and parse(["+V"]).verbose and parse([]).verbose
    assert parse(["Verbose=off"]).verbose is False


def _on_terminal(*args) -> str:
    """What povc writes to its stderr when that is a terminal."""
    leader, follower = pty.openpty()
    # a terminal 100 columns wide (a new pty has none: the bar would be cut to nothing)
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))
    try:
        proc = _povc(*args, stderr=follower)
        os.close(follower)
        follower = None
        chunks = []
        while True:
            try:
                chunk = os.read(leader, 65536)
            except OSError:
                break
            if not chunk:
                break
            chunks.append(chunk)
        assert proc.returncode == 0
        return b"".join(chunks).decode(errors="replace")
    finally:
        os.close(leader)
        if follower is not None:
            os.close(follower)


def test_progress_only_on_a_terminal():
    """The progress bar shows on a terminal, not with -V, and never when stderr is a file or pipe."""
    args = ("render", str(SCENE), "+W64", "+H48", "-F")
    assert "%|" in _on_terminal(*args)
    assert "%|" not in _on_terminal(*args, "-V")
    assert "%|" not in _povc(*args).stderr
