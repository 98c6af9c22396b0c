"""``povc bench`` end to end on one tiny scene at tiny settings (no timing assertions)."""
import csv
import json

import pytest

from compare.bench import build_parser, main_bench, scene_identifiers_used
from compare.bench_runner import parse_povc_output, parse_povray_log
from compare.bench_plots import pareto_front

TINY = """#version 3.7;
#ifndef (Max_Trace_Level) #declare Max_Trace_Level = 3; #end
global_settings { assumed_gamma 1.0 max_trace_level Max_Trace_Level }
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <3, 5, -6> color rgb <1, 1, 1> }
plane { y, -1 pigment { color rgb 0.5 } finish { reflection 0.5 } }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } finish { reflection 0.3 } }
"""


@pytest.fixture(scope="module")
def bench(tmp_path_factory, povray):
    folder = tmp_path_factory.mktemp("bench")
    scene = folder / "tiny.pov"
    scene.write_text(TINY)
    out = folder / "out"
    code = main_bench([str(scene), "--out", str(out), "--quick", "--resolutions", "40x30",
                       "--declare", "Max_Trace_Level=1,2", "--spheres", "10",
                       "--antialias", "+A0.3 +AM2 +R2",
                       "--instances", "1", "--no-generated", "--no-cache",
                       "--flake-depths", "", "--while-iterations", "10", "--includes", ""])
    return code, out


def test_exit_status_and_files(bench):
    code, out = bench
    assert code == 0
    for name in ("bench.json", "bench.csv", "bench_runs.csv", "bench.md", "pareto.png",
                 "ratio.png", "resolution.png", "scaling.png"):
        assert (out / name).is_file() and (out / name).stat().st_size > 0, name


def test_json_records_machine_runs_and_settings(bench):
    _, out = bench
    data = json.loads((out / "bench.json").read_text())
    assert data["complete"]
    m = data["machine"]
    assert m["cores"] >= 1 and m["cpu"] and m["ram_bytes"] > 0 and m["povray_version"]
    settings = {(r["scene"], r["setting"]) for r in data["rows"]}
    assert settings == {("tiny", "40x30"), ("tiny", "40x30 Max_Trace_Level=1"),
                        ("tiny", "40x30 Max_Trace_Level=2"), ("tiny", "40x30 +A0.3 +AM2 +R2"),
                        ("spheres_10", "160x120"),
                        ("instances_1", "160x120"), ("parse_while_10", "160x120")}
    # one POV-Ray and one povc process per setting, alternating
    assert [r["renderer"] for r in data["runs"]] == ["povray", "povc"] * len(settings)
    for run in data["runs"]:
        assert run["ok"], run
        assert run["wall_s"] > 0 and run["render_s"] is not None
        assert run["rays"] > 0 and run["peak_rss_kb"] > 0
        # both renderers' parse times, threads and rays per second per core
        assert run["parse_s"] is not None and run["threads"] >= 1
        if run["render_s"] > 0:
            assert run["rays_per_core_s"] == pytest.approx(
                run["rays"] / run["render_s"] / run["threads"])
        else:  # a trace shorter than the millisecond POV-Ray reports in: no rate to give
            assert run["rays_per_core_s"] is None
    row = next(r for r in data["rows"] if r["setting"] == "40x30 Max_Trace_Level=1")
    assert row["declares"] == {"Max_Trace_Level": "1"}
    assert row["reference"]["declares"] == {"Max_Trace_Level": "2"}
    for which in ("povc_vs_povray", "povc_vs_reference", "povray_vs_reference"):
        err = row["errors"][which]
        assert set(err) >= {"pct_over_2_255", "mean_abs", "flip_mean"}
        assert 0 <= err["pct_over_2_255"] <= 100
    assert row["ratio_wall"] > 0
    aa = next(r for r in data["rows"] if r["varied"] == "antialias")
    assert aa["switches"] == ["+A0.3", "+AM2", "+R2"]
    assert aa["errors"]["povc_vs_povray"]["pct_over_2_255"] <= 0.5      # method 2 in both
    size = next(r for r in data["rows"] if r["scene"] == "instances_1")
    assert size["group"] == "instances" and size["size"] == 1 and size["objects"] == 250
    loop = next(r for r in data["rows"] if r["group"] == "parsing")
    assert loop["size"] == 10 and loop["errors"]["povc_vs_povray"]["pct_over_2_255"] <= 0.5
    assert loop["povc"]["parse_s"] > 0 and loop["povray"]["parse_s"] is not None
    if loop["povray"]["parse_s"] > 0:       # POV-Ray may print 0.000 s for 10 passes
        assert loop["ratio_parse"] == pytest.approx(loop["povc"]["parse_s"]
                                                    / loop["povray"]["parse_s"])


def test_csv_and_markdown(bench):
    _, out = bench
    rows = list(csv.DictReader(open(out / "bench.csv")))
    assert len(rows) == 7
    assert {"scene", "setting", "povc_wall_s", "povray_wall_s", "ratio_wall", "povc_render_s",
            "povray_render_s", "ratio_render", "povc_peak_rss_kb", "povray_peak_rss_kb",
            "povc_vs_povray_pct_over_2_255", "povc_vs_reference_flip_mean", "povc_parse_s",
            "povray_parse_s", "ratio_parse", "povc_rays_per_core_s",
            "povray_rays_per_core_s"} <= set(rows[0])
    assert all(r["povc_parse_s"] and r["povc_rays_per_core_s"] for r in rows)
    runs = list(csv.DictReader(open(out / "bench_runs.csv")))
    assert len(runs) == 14
    md = (out / "bench.md").read_text()
    assert "| scene | povc wall s | POV-Ray wall s | ratio |" in md
    assert "| tiny |" in md and "Machine:" in md
    assert "| povc parse s | POV-Ray parse s |" in md and "Rays per second per core" in md
    assert "## Parsing (160x120)" in md and "| parse_while_10 |" in md


def test_parsers():
    assert parse_povc_output("640x480, 3.95s, 1220721 rays -> out.png\n") == {
        "render_s": 3.95, "rays": 1220721}
    assert parse_povc_output("nothing") == {"render_s": None, "rays": None}
    log = ("Rays:              36349   Saved:                10   Max Level: 5/5\n"
           "Shadow Ray Tests:             40101   Succeeded:                  5046\n"
           "  Parse Time:       0 hours  0 minutes  0 seconds (0.001 seconds)\n"
           "  Trace Time:       0 hours  0 minutes  0 seconds (0.010 seconds)\n"
           "\n@@povc-bench peak_rss_kb=16064@@\n")
    got = parse_povray_log(log)
    assert got["rays"] == 36349 + 40101 and got["render_s"] == 0.01
    assert got["parse_s"] == 0.001 and got["peak_rss_kb"] == 16064


def test_identifiers_and_options(tmp_path):
    scene = tmp_path / "s.pov"
    (tmp_path / "inc.inc").write_text("#declare Y = Accuracy;\n")
    scene.write_text('// Max_Trace_Level only in a comment\n#include "inc.inc"\n')
    assert scene_identifiers_used(scene, ["Accuracy", "Max_Trace_Level"]) == ["Accuracy"]
    args = build_parser().parse_args(["a.pov", "--declare", "A=1,2", "--resolutions", "40x30"])
    assert args.declare == [("A", ["1", "2"])] and args.resolutions == [(40, 30)]
    assert main_bench(["--declare", "bad"]) == 1
    assert main_bench([str(tmp_path / "missing.pov")]) == 1


def test_pareto_front():
    pts = [(1.0, 0.5), (2.0, 0.6), (3.0, 0.1), (0.5, 0.9)]
    assert pareto_front(pts) == [(0.5, 0.9), (1.0, 0.5), (3.0, 0.1)]


def test_plots_survive_failed_runs(bench, tmp_path):
    from compare.bench_plots import write_plots

    _, out = bench
    data = json.loads((out / "bench.json").read_text())
    for row in data["rows"]:
        row["povc"] = {"runs": 1, "ok_runs": 0, "error": "failed"}
        row["errors"]["povc_vs_reference"] = None
    assert set(write_plots(data, tmp_path)) == {"pareto.png", "ratio.png", "resolution.png",
                                                "scaling.png"}
