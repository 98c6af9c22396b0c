"""``povc bench``'s settings, log readers and tables, without rendering (issue 15's columns)."""
import matplotlib.image
import pytest

from compare import bench as B
from compare import bench_scenes as G
from compare.bench_plots import plot_scaling
from compare.bench_report import markdown, rays_summary
from compare.bench_runner import parse_povc_statistics, parse_povray_log, rays_per_core_second
from compare.render_stats import parser_block, render_block


def config(*argv):
    return B._config(B.build_parser().parse_args(list(argv)))


def test_full_bench_has_the_large_antialiased_setting(tmp_path):
    """Without --quick every scene is also timed at 1280x960 +A0.3."""
    scene = tmp_path / "s.pov"
    scene.write_text("sphere { 0, 1 }\n")
    labels = [s.label for s in B.settings_for(scene, config(str(scene)))]
    assert "1280x960 +A0.3" in labels
    quick = [s.label for s in B.settings_for(scene, config(str(scene), "--quick"))]
    assert "1280x960 +A0.3" not in quick and "160x120 +A0.3" in quick


def test_scaling_runs_the_full_sweep_alone():
    """--scaling: 10..100,000 spheres and 1..10,000 instances even with --quick, nothing else."""
    cfg = config("--scaling", "--quick")
    assert cfg.spheres == [10, 100, 1000, 10000, 100000]
    assert cfg.instances == [1, 10, 100, 1000, 10000]
    assert not cfg.scenes and not cfg.generated and cfg.reps == 1
    assert not (cfg.flake_depths or cfg.while_iterations or cfg.includes)
    small = config("--quick")
    assert max(small.spheres) == 1000 and max(small.instances) == 100


def test_parsing_runs_the_parsing_set_alone():
    cfg = config("--parsing")
    assert cfg.flake_depths == [4, 5] and cfg.while_iterations == [100000]
    assert cfg.includes == ["textures.inc", "woods.inc", "stones.inc", "skies.inc"]
    assert not cfg.spheres and not cfg.instances and not cfg.generated
    both = config("--parsing", "--scaling")
    assert both.spheres and both.flake_depths


def test_refusals(tmp_path):
    scene = tmp_path / "s.pov"
    scene.write_text("sphere { 0, 1 }\n")
    assert B.main_bench(["--scaling", str(scene)]) == 1
    assert B.main_bench(["--parsing", "--includes", "nosuch.inc"]) == 1


def test_parsing_set_files(tmp_path):
    made = G.parsing_set(tmp_path, [2], [30], ["stones.inc", "skies.inc"])
    assert [(n, s) for n, s, _ in made] == [("parse_sphereflake_2", 2), ("parse_while_30", 30),
                                            ("parse_stones_inc", None), ("parse_skies_inc", None)]
    texts = {n: p.read_text() for n, _, p in made}
    assert "Flake(<0, 0, 0>, 1, y, 2)" in texts["parse_sphereflake_2"]
    assert "#while (I < 30)" in texts["parse_while_30"]
    # stones.inc and skies.inc use colors.inc's names: it is included first
    for name, inc in (("parse_stones_inc", "stones.inc"), ("parse_skies_inc", "skies.inc")):
        assert texts[name].index('"colors.inc"') < texts[name].index(f'"{inc}"')


def test_povc_statistics_read_back():
    """The parse time and threads ``povc render +GS`` prints are what the bench reads."""
    log = (parser_block(1.234) + "\n"
           + render_block({"seconds": 0.5, "rays": 1000, "workers": 2}, 40, 30) + "\n")
    assert parse_povc_statistics(log) == {"parse_s": 1.234, "threads": 2}
    assert parse_povc_statistics("") == {"parse_s": None, "threads": None}


def test_povray_threads_and_bounding():
    log = ("Parser Time\n"
           "  Parse Time:       0 hours  0 minutes  2 seconds (2.345 seconds)\n"
           "              using 1 thread(s) with 2.300 CPU-seconds total\n"
           "  Bounding Time:    0 hours  0 minutes  0 seconds (0.120 seconds)\n"
           "              using 1 thread(s) with 0.110 CPU-seconds total\n"
           "Rays:              36349   Saved:                10   Max Level: 5/5\n"
           "Shadow Ray Tests:             40101   Succeeded:                  5046\n"
           "  Trace Time:       0 hours  0 minutes  0 seconds (0.500 seconds)\n"
           "              using 2 thread(s) with 0.990 CPU-seconds total\n")
    got = parse_povray_log(log)
    assert got["parse_s"] == 2.345 and got["bounding_s"] == 0.12 and got["threads"] == 2
    assert rays_per_core_second(got) == pytest.approx((36349 + 40101) / 0.5 / 2)
    assert rays_per_core_second({"rays": 10, "render_s": 0.0, "threads": 1}) is None


def _row(scene, group, povc, povray, **extra):
    row = {"scene": scene, "group": group, "size": extra.pop("size", None), "setting": "160x120",
           "width": 160, "height": 120, "pixels": 19200, "varied": "resolution",
           "povc": povc, "povray": povray,
           "errors": {"povc_vs_povray": {"pct_over_2_255": 0.0}}, **extra}
    for key in ("wall", "render", "parse"):
        a, b = povc.get(f"{key}_s"), povray.get(f"{key}_s")
        row[f"ratio_{key}"] = a / b if a and b else None
    return row


def _result(rows):
    return {"rows": rows, "started": "now", "machine": {},
            "config": {"reps": 1, "scaling_resolution": "160x120"}}


def test_tables_and_rays_line():
    fast = {"wall_s": 1.0, "render_s": 0.5, "parse_s": 0.25, "rays_per_core_s": 2e6,
            "peak_rss_kb": 2048}
    slow = {"wall_s": 2.0, "render_s": 1.0, "parse_s": 1.0, "rays_per_core_s": 4e6,
            "peak_rss_kb": 1024, "bounding_s": 0.25}
    rows = [_row("a", "scenes", fast, slow), _row("b", "scenes", fast, slow),
            _row("spheres_10", "spheres", fast, slow, size=10, objects=10),
            _row("instances_2", "instances", fast, slow, size=2, objects=500),
            _row("parse_while_5", "parsing", fast, slow, size=5)]
    head, md = markdown(_result(rows), (160, 120))
    assert "| a | 1.00 | 2.00 | 0.5× | 0.50 | 1.000 | 0.5× | 0.250 | 1.000 | 0.2× | 2.00 | 4.00 | 0.00 |" in head
    assert "**povc 2.00 M**, POV-Ray 4.00 M" in head
    assert ("| instances_2 | 500 | 0.50 | 1.000 | 0.5× | 0.250 | 0.4× | 0.25 | 1.000 | 1.00 | "
            "2.00 | 2 | 1 | 0.00 |") in md
    assert "| parse_while_5 | 0.25 | 1.000 | 0.2× |" in md
    assert rays_summary([]) is None
    head, _ = markdown(_result(rows[2:]), (160, 120))      # --scaling, --parsing: no scenes
    assert "| spheres_10 | 10 |" in head and "| parse_while_5 |" in head


def test_scaling_plot_has_the_ratio_panel(tmp_path):
    a = {"wall_s": 1.0, "render_s": 0.5, "parse_s": 0.2, "peak_rss_kb": 2048}
    b = {"wall_s": 2.0, "render_s": 0.25, "parse_s": 0.1, "peak_rss_kb": 1024}
    rows = [_row(f"spheres_{n}", "spheres", a, b, size=n, objects=n) for n in (10, 100)]
    path = tmp_path / "scaling.png"
    assert plot_scaling(rows, path)
    height, width = matplotlib.image.imread(path).shape[:2]
    assert width / height > 3.5          # one sweep: three panels (time, memory, ratio), not two
