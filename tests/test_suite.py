"""``povc suite``: the project's scenes against POV-Ray, and a survey of a scene folder."""
import json
import stat
from pathlib import Path

import pytest

from compare.cli import main
from compare.discover import distribution_scenes, find_scenes
from compare.suite import SuiteSettings, blocking_feature, run_suite
from compare.worker import handle

from scene_files import SAME_WORKER
from test_report import check_page_matches

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"
SPHERE = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <3, 5, -6> color rgb 1 }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0.5, 0.2> } }
"""


@SAME_WORKER
def test_every_project_scene_passes_at_80x60(povray, tmp_path, capsys):
    """The project's scenes (``scenes/*.pov``; ``scenes/stress`` has its own checks)."""
    report = tmp_path / "report"
    project = sorted(SCENES.glob("*.pov"))
    code = main(["suite", *map(str, project), "+W80", "+H60", "--report", str(report),
                 "--jobs", "2"])
    out = capsys.readouterr().out
    summary = json.loads((report / "summary.json").read_text())
    assert [r["path"] for r in summary["scenes"]] == [str(p) for p in project]
    failed = {r["scene"]: r["message"] for r in summary["scenes"] if r["verdict"] != "pass"}
    assert not failed
    assert code == 0 and summary["exit_status"] == 0
    assert out.startswith("suite: ") and len(out.strip().splitlines()) == 1
    for row in summary["scenes"]:
        assert (row["width"], row["height"]) == (80, 60)
        assert set(row["images"]) == {"povray", "povc", "diff", "flip"}
        for rel in row["images"].values():
            assert (report / rel).is_file()
        assert row["times"]["povc_render_s"] is not None
        assert row["metrics"]["ssim_mean"] is not None and row["metrics"]["flip_mean"] is not None
    check_page_matches(summary, (report / "index.html").read_text())


@pytest.fixture
def survey(tmp_path):
    """A small stand-in for POV-Ray's scene folder."""
    root = tmp_path / "scenes"
    for sub in ("good", "bad", "anim", "parts"):
        (root / sub).mkdir(parents=True)
    (root / "good" / "tint.inc").write_text("#declare Tint = rgb <0.2, 0.4, 1>;\n")
    (root / "good" / "good.pov").write_text(
        SPHERE.replace("color rgb <1, 0.5, 0.2>", "color Tint")
        .replace("global_settings", '#include "tint.inc"\nglobal_settings'))
    (root / "bad" / "composite.pov").write_text(
        SPHERE + "composite { sphere { 0, 1 } }\n")
    (root / "anim" / "anim.pov").write_text(SPHERE + "sphere { <2 * clock - 1, 1, 0>, 0.4 "
                                                     "pigment { rgb <0, clock, 1> } }\n")
    (root / "anim" / "anim.ini").write_text("Initial_Frame=1\nFinal_Frame=10\n")
    (root / "parts" / "whole.pov").write_text(SPHERE + '#include "piece.pov"\n')
    (root / "parts" / "piece.pov").write_text("sphere { x, 0.5 pigment { rgb 1 } }\n")
    return root


def test_povray_scenes_survey(povray, survey, tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("POVC_POVRAY_SCENES", str(survey))
    report, md = tmp_path / "report", tmp_path / "coverage.md"
    code = main(["suite", "--povray-scenes", "+W32", "+H24", "--report", str(report),
                 "--coverage-md", str(md)])
    assert code == 2  # an unsupported scene counts as a failure
    summary = json.loads((report / "summary.json").read_text())
    verdicts = {r["scene"]: r["verdict"] for r in summary["scenes"]}
    assert verdicts == {"bad/composite.pov": "unsupported", "good/good.pov": "pass",
                        "parts/whole.pov": "pass", "anim/anim.pov": "pass"}
    assert {s["scene"] for s in summary["skipped"]} == {"parts/piece.pov"}
    anim = next(r for r in summary["scenes"] if r["scene"] == "anim/anim.pov")
    assert anim["animation"] and [f["frame"] for f in anim["frames"]] == [1, 6, 10]
    assert [f["clock"] for f in anim["frames"]] == pytest.approx([0, 5 / 9, 1], abs=1e-6)
    for f in anim["frames"]:
        assert f["verdict"] == "pass" and f["images"]["povray"].endswith(
            f"povray{f['frame']:02d}.png") and (report / f["images"]["povc"]).is_file()
    assert "anim/anim.pov: frame" not in json.dumps(summary["skipped"])
    bad = next(r for r in summary["scenes"] if r["verdict"] == "unsupported")
    assert (bad["feature"], bad["feature_kind"]) == ("composite", "keyword")
    assert "composite.pov:6:" in bad["message"] and not bad["images"]
    assert summary["coverage"] == [{"feature": "composite", "kind": "keyword", "scenes": 1,
                                    "examples": ["bad/composite.pov"]}]
    assert "| `composite` | keyword | 1 | bad/composite.pov |" in md.read_text()
    check_page_matches(summary, (report / "index.html").read_text())
    assert "4 scenes: 3 pass, 1 unsupported, 1 skipped" in capsys.readouterr().out
    assert "4 scenes (1 of them animations, compared at a few frames each)" in md.read_text()


def test_animations_are_skipped_when_asked(tmp_path, survey):
    entries, skipped = distribution_scenes(survey, animations=False)
    assert "anim/anim.pov" not in {e.name for e in entries}
    assert {s.name for s in skipped} == {"anim/anim.pov", "parts/piece.pov"}
    entries, _ = distribution_scenes(survey)
    assert {e.name: e.ini for e in entries}["anim/anim.pov"] == survey / "anim" / "anim.ini"


def test_header_options_and_command_line_precedence(povray, tmp_path):
    scene = tmp_path / "s.pov"
    scene.write_text('// povc: options="+W40 +H30" reason="small" fail-pct=99\n' + SPHERE)
    settings = SuiteSettings(report=tmp_path / "r")
    row = run_suite(find_scenes([scene]), settings)["scenes"][0]
    assert (row["width"], row["height"], row["reason"]) == (40, 30, "small")
    assert row["thresholds"]["fail_pct"] == 99 and row["verdict"] == "pass"
    settings = SuiteSettings(report=tmp_path / "r2", pov_args=("+W24",))
    row = run_suite(find_scenes([scene]), settings)["scenes"][0]
    assert (row["width"], row["height"]) == (24, 30)


def test_bad_header_is_an_error_row(tmp_path):
    scene = tmp_path / "s.pov"
    scene.write_text("// povc: fail-pct=lots\n" + SPHERE)
    summary = run_suite(find_scenes([scene]), SuiteSettings(report=tmp_path / "r"))
    row = summary["scenes"][0]
    assert row["verdict"] == "error" and "fail-pct" in row["message"]
    assert summary["exit_status"] == 2


def test_a_slow_scene_times_out(tmp_path):
    scene = tmp_path / "slow.pov"
    scene.write_text("#declare I = 0;\n#while (I < 100000000)\n#declare I = I + 1;\n#end\n"
                     + SPHERE)
    settings = SuiteSettings(report=tmp_path / "r", povc_timeout=1.0)
    row = run_suite(find_scenes([scene]), settings)["scenes"][0]
    assert row["verdict"] == "timeout" and "1s" in row["message"]


def test_povray_failing_is_a_reference_error(tmp_path, monkeypatch):
    fake = tmp_path / "povray"
    fake.write_text('#!/bin/sh\nif [ "$1" = --version ]; then echo "POV-Ray 3.7.0.10"; exit 0; fi\n'
                    'echo "File \'x.pov\' line 1: Parse Error: fake failure"; exit 1\n')
    fake.chmod(fake.stat().st_mode | stat.S_IEXEC)
    monkeypatch.setenv("POVRAY", str(fake))
    scene = tmp_path / "s.pov"
    scene.write_text(SPHERE)
    settings = SuiteSettings(report=tmp_path / "r", cache_dir=tmp_path / "cache")
    row = run_suite(find_scenes([scene]), settings)["scenes"][0]
    assert row["verdict"] == "reference-error" and "fake failure" in row["message"]


def test_worker_reports_a_crash_as_error(tmp_path, monkeypatch):
    import compare.povc

    def boom(*a, **k):
        raise ZeroDivisionError("deep in the tracer")
    monkeypatch.setattr(compare.povc, "load", boom)
    answer = handle({"scene": str(tmp_path / "s.pov"), "args": ["+W8", "+H6"]})
    assert answer["status"] == "error"
    assert answer["message"] == "ZeroDivisionError: deep in the tracer"
    assert "boom" in answer["traceback"]


def test_worker_captures_the_scene_output(tmp_path):
    scene = tmp_path / "s.pov"
    scene.write_text('#debug "hello from the scene\\n"\n' + SPHERE)
    answer = handle({"scene": str(scene), "args": ["+W8", "+H6"]})
    assert answer["status"] == "ok" and "hello from the scene" in answer["log"]


def test_blocking_feature():
    assert blocking_feature("a.pov:3:1: 'lathe' is a POV-Ray keyword povc does not "
                            "support yet") == ("lathe", "keyword")
    assert blocking_feature("a.pov:3:1: expected '}' but found 'on'") == \
        ("expected '}' but found 'on'", "parse error")
    assert blocking_feature("/x/a.pov:9:2: a light_source inside union is not supported yet"
                            )[1] == "unsupported"


def test_distribution_limit_spreads_over_folders(tmp_path):
    for folder in "abcd":
        for i in range(5):
            (tmp_path / folder).mkdir(exist_ok=True)
            (tmp_path / folder / f"{i}.pov").write_text(SPHERE)
    entries, skipped = distribution_scenes(tmp_path, limit=4)
    assert [e.name for e in entries] == ["a/0.pov", "b/0.pov", "c/0.pov", "d/0.pov"]
    assert not skipped
    assert len(distribution_scenes(tmp_path)[0]) == 20


def test_find_scenes(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "b.pov").write_text(SPHERE)
    (tmp_path / "a.pov").write_text(SPHERE)
    names = [e.path.name for e in find_scenes([tmp_path, tmp_path / "a.pov"])]
    assert names == ["a.pov", "b.pov"]
    with pytest.raises(FileNotFoundError):
        find_scenes([tmp_path / "absent"])


def test_povray_warnings_reach_the_report(povray, tmp_path):
    scene = tmp_path / "w.pov"  # no assumed_gamma: POV-Ray 3.7 warns
    scene.write_text(SPHERE.replace("global_settings { assumed_gamma 1.0 }\n", ""))
    settings = SuiteSettings(report=tmp_path / "r")
    summary = run_suite(find_scenes([scene]), settings)
    row = summary["scenes"][0]
    assert any("assumed_gamma" in w for w in row["povray_warnings"])
    from compare.report import render_html
    page = render_html(summary)
    assert "POV-Ray warnings (" in page and "assumed_gamma" in page


def test_povc_renders_with_the_options_povray_gets(tmp_path):
    """The suite's povc side is handed every option the reference renders with (antialiasing,
    declares), not the size alone: a declare reaches the scene."""
    from compare.worker import handle
    scene = tmp_path / "s.pov"
    scene.write_text('#debug concat("Q=", str(Q, 0, 1), "\\n")\nsphere { 0, 1 }\n')
    answer = handle({"scene": str(scene), "args": ["+W8", "+H6", "+A0.3", "Declare=Q=2.5"]})
    assert answer["status"] == "ok" and "Q=2.5" in answer["log"]
