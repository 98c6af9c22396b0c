"""Shared fixtures: the POV-Ray reference, and side-by-side renders that leave
evidence behind when a comparison fails.

``render_both(scene, width, height)`` returns (POV-Ray uint8, povc uint8);
when the test then fails, both images, the difference amplified x16 and the
metrics go to ``out/test-failures/<test-name>/`` (or ``$POVC_TEST_FAILURES``).
"""
from __future__ import annotations

import json
import os
import re
import subprocess
from dataclasses import dataclass, replace
from pathlib import Path

import pytest

pytest_plugins = ["pytester"]

ROOT = Path(__file__).resolve().parent.parent
FAILURES = Path(os.environ.get("POVC_TEST_FAILURES", ROOT / "out" / "test-failures"))


@dataclass(frozen=True)
class Povray:
    exe: str
    version: str
    include_dir: Path | None


def _runs_povray(item) -> bool:
    """A test that renders or parses in POV-Ray: it asks for the reference (the ``povray`` fixture)
    or its module takes something from compare.povray, which drives it."""
    if "povray" in item.fixturenames:
        return True
    module = getattr(item, "module", None)
    return any(getattr(value, "__module__", None) == "compare.povray" for value in vars(module).values()) \
        if module is not None else False


def pytest_collection_modifyitems(config, items):
    """Mark the POV-Ray runs ``povray``: ``pytest -m 'not povray'`` (``make test-fast``) is the
    quick subset a developer runs while working; CI runs everything."""
    for item in items:
        if _runs_povray(item):
            item.add_marker(pytest.mark.povray)


@pytest.hookimpl(hookwrapper=True, tryfirst=True)
def pytest_runtest_makereport(item, call):
    """Keep each phase's report on the item, for fixtures to see how the test went."""
    outcome = yield
    report = outcome.get_result()
    setattr(item, "rep_" + report.when, report)


@pytest.fixture(scope="session")
def povray() -> Povray:
    """POV-Ray 3.7; missing it is a failure (the suite is meaningless without it)."""
    from compare.povray import PovrayError, find_povray, include_dir, povray_version

    try:
        exe = find_povray()
        version = povray_version(exe)
    except PovrayError as e:
        problem = str(e)
    else:
        return Povray(exe, version, include_dir(exe))
    pytest.fail(f"{problem}\nThe tests compare against POV-Ray 3.7: run 'make test' as root "
                "(it installs POV-Ray), or install povray and povray-includes.", pytrace=False)


def _folder_name(name: str) -> str:
    return re.sub(r"[^\w.-]+", "_", name).strip("_") or "test"


@pytest.fixture
def render_both(povray, request):
    """A function ``(scene_path, width, height, *, library_paths=()) -> (povray, povc)``.

    Both images are uint8 (H, W, 3); the POV-Ray one comes from the cache
    when the scene and everything it includes are unchanged.
    """
    from compare.expectations import read_expectations
    from compare.options import RenderOptions, parse as parse_options
    from compare.povc import render_uint8
    from compare.povray import render_reference

    shots = []

    def render(scene_path, width, height, *, library_paths=()):
        opts = RenderOptions(width=width, height=height,
                             library_paths=tuple(str(p) for p in library_paths))
        header = read_expectations(scene_path).options     # a scene's own switches (+WT1 ...)
        if header:
            opts = replace(parse_options(header, defaults=opts), width=width, height=height)
        reference = render_reference(scene_path, opts).image
        ours, _ = render_uint8(scene_path, opts)
        shots.append((Path(scene_path).stem, reference, ours))
        return reference, ours

    yield render

    report = getattr(request.node, "rep_call", None)
    if report is not None and report.failed and shots:
        _save_evidence(FAILURES / _folder_name(request.node.name), shots)


@pytest.fixture
def povray_pattern_values(povray, tmp_path):
    """A function ``(pattern_block, points) -> values``: POV-Ray's pattern values at the points.

    POV-Ray evaluates ``function { pattern { BLOCK } }`` at each point while it
    parses a tiny scene and prints the values (10 decimals) with #debug.
    """
    import numpy as np

    def values(pattern_block, points):
        lines = ["#version 3.7;", f"#declare F = function {{ pattern {{ {pattern_block} }} }}"]
        for p in points:
            x, y, z = (float(c) for c in p)
            lines.append(f'#debug concat("V ", str(F({x!r}, {y!r}, {z!r}), 0, 10), "\\n")')
        lines.append("camera { location -5 look_at 0 }")
        scene = tmp_path / "values.pov"
        scene.write_text("\n".join(lines) + "\n")
        proc = subprocess.run([povray.exe, "-D", "+W8", "+H8", "-GR", "-GS", f"+O{tmp_path / 'x.png'}", str(scene)],
                              cwd=tmp_path, capture_output=True, text=True, timeout=120)
        out = [float(line.split()[1]) for line in (proc.stdout + proc.stderr).splitlines() if line.startswith("V ")]
        assert len(out) == len(points), proc.stdout + proc.stderr
        return np.array(out)

    return values


def _save_evidence(folder: Path, shots) -> None:
    from compare.images import amplified_difference, write_uint8
    from compare.metrics import difference_metrics

    for i, (stem, reference, ours) in enumerate(shots):
        where = folder if len(shots) == 1 else folder / f"{i}-{_folder_name(stem)}"
        where.mkdir(parents=True, exist_ok=True)
        write_uint8(where / "povray.png", reference)
        write_uint8(where / "povc.png", ours)
        if reference.shape == ours.shape:
            write_uint8(where / "diff.png", amplified_difference(reference, ours))
            m = difference_metrics(reference, ours)
            m["psnr"] = None if m["psnr"] == float("inf") else m["psnr"]
            (where / "metrics.json").write_text(json.dumps(m, indent=2) + "\n")
