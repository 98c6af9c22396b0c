"""A suite's report is written as its rows finish, so an interrupted run keeps what finished."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from compare import cli
from compare.live_report import LiveReport
from compare.discover import SceneEntry
from compare.suite import SuiteSettings, planned

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"

# Fast in POV-Ray; in povc a 200x200 area light (povc's own #ifdef): a render that outlasts the test.
SLOW = """#version 3.7;
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3>, rgb 1
#ifdef (povc) area_light x, y, 200, 200 #end
}
sphere { 0, 1 pigment { rgb 1 } }
plane { y, -1 pigment { rgb 0.5 } }
"""


def _rows(settings: SuiteSettings, names) -> list[dict]:
    """Rows as a suite plans them, each given a verdict."""
    entries = [SceneEntry(SCENES / n, n) for n in names]
    return [dict(row, verdict="pass") for _, _, row, _ in planned(entries, settings)]


def _scenes(report: Path) -> list[str]:
    try:
        return [Path(r["scene"]).name
                for r in json.loads((report / "summary.json").read_text())["scenes"]]
    except (OSError, ValueError):
        return []


def test_rows_are_written_in_suite_order_as_they_come_unless_writing_takes_too_long(tmp_path):
    settings = SuiteSettings(report=tmp_path)
    a, _, c = _rows(settings, ["01_sphere.pov", "04_checker.pov", "10_include.pov"])
    live = LiveReport(settings)
    live.add(2, c)
    assert _scenes(tmp_path) == ["10_include.pov"] and (tmp_path / "index.html").is_file()
    live.add(0, a)                                  # right after a write: soon after, by a timer
    deadline = time.monotonic() + 5
    while len(_scenes(tmp_path)) < 2 and time.monotonic() < deadline:
        time.sleep(0.02)
    assert _scenes(tmp_path) == ["01_sphere.pov", "10_include.pov"]
    live = LiveReport(settings, share=1e-9)         # writes may take no time: the first only
    live.add(2, c)
    live.add(0, a)
    assert _scenes(tmp_path) == ["10_include.pov"]
    live.flush()
    assert _scenes(tmp_path) == ["01_sphere.pov", "10_include.pov"]
    assert not list(tmp_path.glob(".*"))            # written whole, no partial files left


def test_an_interrupted_local_suite_keeps_what_finished_and_resumes(tmp_path):
    """``povc suite --jobs 2``, Ctrl-C while povc renders the third scene: the report holds the
    two finished rows, the process ends at once, and --resume runs only the third."""
    slow = tmp_path / "slow.pov"
    slow.write_text(SLOW)
    report = tmp_path / "report"
    scenes = [str(SCENES / "01_sphere.pov"), str(SCENES / "04_checker.pov"), str(slow)]
    args = ["suite", *scenes, "+W32", "+H24", "--jobs", "2", "--report", str(report)]
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    # SIGINT as a terminal sends it (a shell's background job would have it ignored)
    run = subprocess.Popen([sys.executable, "-m", "compare.cli", *args], cwd=ROOT, env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        deadline = time.monotonic() + 120
        while len(_scenes(report)) < 2 and run.poll() is None and time.monotonic() < deadline:
            time.sleep(0.1)
        assert run.poll() is None, run.communicate()
        assert _scenes(report) == ["01_sphere.pov", "04_checker.pov"]
        time.sleep(0.5)                               # the slow scene is rendering now
        run.send_signal(signal.SIGINT)
        interrupted = time.monotonic()
        _, err = run.communicate(timeout=90)
    finally:
        if run.poll() is None:
            run.kill()
    # it ends at once, not after the slow render (minutes): a loose bound, as CI machines are busy
    assert time.monotonic() - interrupted < 90
    assert run.returncode == 130 and "interrupted" in err
    summary = json.loads((report / "summary.json").read_text())
    assert [r["verdict"] for r in summary["scenes"]] == ["pass", "pass"]
    assert all((report / r["images"]["povc"]).is_file() for r in summary["scenes"])

    slow.write_text(SLOW.replace("#ifdef (povc) area_light x, y, 200, 200 #end", ""))
    assert cli.main([*args, "--resume"]) == 0
    rows = json.loads((report / "summary.json").read_text())["scenes"]
    assert [r.get("resumed", False) for r in rows] == [True, True, False]
    assert [r["verdict"] for r in rows] == ["pass", "pass", "pass"]
