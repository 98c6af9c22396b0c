"""The ``povc`` command line: its output, its exit codes, its error paths."""
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TINY = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <3, 5, -6> color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } }
"""
# Line 3 closes a brace nobody opened.
MALFORMED = """#version 3.7;
camera { location <0, 0, -4> look_at <0, 0, 0> }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } } }
"""
HEAVY = ("matplotlib", "skimage", "flip_evaluator")


def _env():
    path = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))
    return dict(os.environ, PYTHONPATH=path)


def povc(*args, cwd=None):
    """Run the povc command in a fresh interpreter: (exit code, stdout, stderr)."""
    env = _env()
    proc = subprocess.run([sys.executable, "-m", "compare.cli", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, env=env, timeout=300)
    return proc.returncode, proc.stdout, proc.stderr


@pytest.fixture
def tiny(tmp_path):
    path = tmp_path / "tiny.pov"
    path.write_text(TINY)
    return path


# ---- errors that need no renderer --------------------------------------------

def test_missing_scene(tmp_path):
    code, out, err = povc("render", tmp_path / "nope.pov")
    assert code == 1 and "scene not found" in err and "nope.pov" in err
    assert "Traceback" not in err


def test_unknown_povray_option_is_named(tiny):
    code, _, err = povc("render", tiny, "+W10", "+Zap")
    assert code == 1 and "+Zap" in err and "Traceback" not in err


def test_antialiasing_is_accepted(tiny):
    code, _, err = povc("render", tiny, "+W8", "+H6", "+A0.3")
    assert code == 0 and "Traceback" not in err, err


def test_usage_errors_exit_1():
    code, _, err = povc("frobnicate")
    assert code == 1 and "usage" in err


def test_cli_modules_do_not_import_heavy_libraries():
    code = ("import sys, compare.cli, compare.povray, compare.povc, compare.options, "
            "compare.images, compare.diff, compare.suite, compare.report, compare.discover, "
            "compare.expectations, compare.worker; print([m for m in %r if m in sys.modules])" % (HEAVY,))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=_env(), check=True).stdout
    assert out.strip() == "[]"


# ---- with the scene compiler and the tracer -----------------------------------

def test_malformed_scene_reports_file_line_col_and_keeps_output(tmp_path):
    scene = tmp_path / "bad.pov"
    scene.write_text(MALFORMED)
    output = tmp_path / "bad.png"
    output.write_bytes(b"precious")
    code, out, err = povc("render", scene, "+W16", "+H12", "-o", output)
    assert code == 1
    assert "Traceback" not in err
    m = re.match(r"^([^:\n]+):(\d+):(\d+): \S", err)
    assert m, err
    assert Path(m.group(1)).resolve() == scene.resolve() and m.group(2) == "3"
    assert output.read_bytes() == b"precious"


def test_render_writes_the_image_and_one_summary_line(tiny):
    code, out, err = povc("render", tiny, "+W32", "+H24")
    assert code == 0, err
    assert "Traceback" not in err
    lines = out.strip().splitlines()
    assert len(lines) == 1
    m = re.fullmatch(r"32x24, \d+\.\d\d\ds, (\d+) rays -> (.+)", lines[0])
    assert m, lines[0]
    assert int(m.group(1)) >= 32 * 24
    assert Path(m.group(2)) == tiny.with_suffix(".png")
    from compare.images import read_image
    assert read_image(tiny.with_suffix(".png")).shape == (24, 32, 3)


def test_render_output_from_plus_o(tiny, tmp_path):
    target = tmp_path / "sub" / "x.png"
    target.parent.mkdir()
    code, out, err = povc("render", tiny, "+W8", "+H6", f"+O{target}")
    assert code == 0, err
    assert target.is_file()
    assert out.strip().endswith(f"-> {target}")


def test_render_does_not_import_heavy_libraries(tiny):
    code = ("import sys; from compare.cli import main; rc = main(['render', %r, '+W8', '+H6']);"
            "print(rc, [m for m in %r if m in sys.modules])" % (str(tiny), HEAVY))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=_env()).stdout
    assert out.strip().splitlines()[-1] == "0 []"


def test_compare_writes_images_and_metrics(povray, tiny, tmp_path, monkeypatch):
    monkeypatch.setenv("POVC_CACHE", str(tmp_path / "cache"))
    out_dir = tmp_path / "cmp"
    code, out, err = povc("compare", tiny, "+W32", "+H24", "--out", out_dir)
    assert code in (0, 1, 2), err
    assert "Traceback" not in err
    for name in ("povray.png", "povc.png", "diff.png", "flip.png", "metrics.json"):
        assert (out_dir / name).is_file(), name
    record = json.loads((out_dir / "metrics.json").read_text())
    assert record["verdict"]["code"] == code
    assert {"max_abs", "pct_within_2_255", "psnr", "flip_mean", "ssim_mean",
            "ssim_min_8x8"} <= set(record["metrics"])
    assert 0 <= record["metrics"]["flip_mean"] <= 1
    assert len(out.strip().splitlines()) == 1
    assert out.split(": ", 1)[1].startswith(("PASS", "WARNING", "FAILURE"))


def test_compare_rejects_inverted_thresholds(tiny):
    code, _, err = povc("compare", tiny, "--fail-pct", "99.9", "--warn-pct", "99")
    assert code == 1 and "--fail-pct" in err and "Traceback" not in err


def test_diff_runs_as_a_command(tmp_path):
    import numpy as np
    from compare.images import write_uint8
    write_uint8(tmp_path / "a.png", np.zeros((4, 4, 3), np.uint8))
    code, out, err = povc("diff", tmp_path / "a.png", tmp_path / "a.png")
    assert code == 0 and out.strip().endswith("PASS"), err
    code, out, err = povc("diff", tmp_path / "a.png", tmp_path / "none.png")
    assert code == 4 and "Traceback" not in err


def test_suite_usage_errors(tmp_path):
    code, _, err = povc("suite", tmp_path / "absent", "--report", tmp_path / "r")
    assert code == 1 and "absent" in err and "Traceback" not in err
    code, _, err = povc("suite", "--limit", "3", "--report", tmp_path / "r")
    assert code == 1 and "--povray-scenes" in err


def test_a_refusal_found_while_preparing_is_reported_at_its_place(tiny, monkeypatch, capsys, tmp_path):
    """tracer.refusals.Unsupported (a combination seen only once the scene is prepared) is a scene
    error, FILE:LINE:COL and exit 1, not "internal error"; the output file is not written."""
    from compare import cli
    from tracer.refusals import Unsupported

    def refuse(*_args, **_kwargs):
        raise Unsupported("no_image or no_reflection on part of this object is not supported yet",
                          f"{tiny}:5:1")
    monkeypatch.setattr(cli, "cmd_render", refuse)
    out = tmp_path / "out.png"
    assert cli.main(["render", str(tiny), "+W8", "+H6", "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert err.strip() == f"{tiny}:5:1: no_image or no_reflection on part of this object is not supported yet"
    assert not out.exists()
