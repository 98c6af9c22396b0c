"""The suite report: index.html is made from the same data as summary.json."""
import json
from html.parser import HTMLParser

from compare.report import coverage_markdown, format_metric, render_html, write_report
from compare.suite import METRICS, coverage, exit_status


class ReportParser(HTMLParser):
    """Scene rows (with their metric cells and images) and coverage rows of a report page."""

    def __init__(self):
        super().__init__()
        self.rows, self.features, self.scripts = {}, [], 0
        self._row, self._cell = None, None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        cls = a.get("class", "").split()
        if tag == "tr" and "scene" in cls:
            self._row = self.rows.setdefault(a["data-scene"], {
                "verdict": a["data-verdict"], "metrics": {}, "images": [], "times": {}})
        elif tag == "tr" and "feature" in cls:
            self.features.append((a["data-feature"], int(a["data-count"])))
        elif tag == "td" and self._row is not None and "data-metric" in a:
            self._cell = [a["data-metric"], a["data-value"], ""]
        elif tag == "td" and self._row is not None and "data-time" in a:
            self._row["times"][a["data-time"]] = a["data-value"]
        elif tag == "img" and self._row is not None:
            self._row["images"].append((a["src"], a.get("data-other")))
        elif tag == "script":
            self.scripts += 1

    def handle_data(self, data):
        if self._cell is not None:
            self._cell[2] += data

    def handle_endtag(self, tag):
        if tag == "td" and self._cell is not None:
            key, value, text = self._cell
            self._row["metrics"][key] = (value, text)
            self._cell = None
        elif tag == "tr":
            self._row = None


def parse(page: str) -> ReportParser:
    p = ReportParser()
    p.feed(page)
    return p


def _row(name, verdict, metrics=None, **kw):
    row = {"scene": name, "path": f"/x/{name}", "slug": name.replace("/", "_"),
           "verdict": verdict, "message": kw.pop("message", ""), "reason": "",
           "feature": None, "feature_kind": None, "width": 80, "height": 60, "options": [],
           "thresholds": {}, "metrics": metrics or {}, "times": {}, "povray_warnings": [],
           "povc_log": "", "images": {}}
    row.update(kw)
    return row


def sample_summary():
    good = {"pct_within_2_255": 100.0, "max_abs": 0, "mean_abs": 0.0, "rmse": 0.0,
            "psnr": None, "flip_mean": 0.0, "ssim_mean": 1.0, "ssim_min_8x8": 1.0}
    bad = {"pct_within_2_255": 93.25, "max_abs": 200, "mean_abs": 4.5, "rmse": 12.25,
           "psnr": 26.375, "flip_mean": 0.125, "ssim_mean": 0.875, "ssim_min_8x8": None}
    images = {k: f"scenes/s/{k}.png" for k in ("povray", "povc", "diff", "flip")}
    rows = [
        _row("a/good.pov", "pass", good, images=images,
             times={"povray_trace_s": 0.5, "povc_render_s": 1.25, "povray_cached": True},
             povray_warnings=["Parse Warning: <max_gradient> & more"]),
        _row("b/bad.pov", "fail", bad, images=images, message="FAILURE: 93.250% ..."),
        _row("c/lathe.pov", "unsupported", feature="lathe", feature_kind="keyword",
             message="c/lathe.pov:3:1: 'lathe' is a POV-Ray keyword povc does not support yet"),
        _row("d/lathe2.pov", "unsupported", feature="lathe", feature_kind="keyword",
             message="..."),
        _row('e/"odd" <name>.pov', "unsupported", feature="expected '}' but found 'on'",
             feature_kind="parse error", message="x"),
        _row("f/crash.pov", "error", message="ZeroDivisionError: <boom>"),
    ]
    counts = {}
    for r in rows:
        counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
    return {"schema": 1, "tool": "povc suite", "created": "2024-01-01T00:00:00+00:00",
            "command": [], "povray_version": "3.7.0.10", "settings": {"pov_args": ["+W80"],
            "jobs": 1, "povc_timeout_s": 60, "povray_timeout_s": 300}, "total": len(rows),
            "counts": counts, "exit_status": exit_status(rows), "seconds": 1.0,
            "metrics": list(METRICS), "scenes": rows, "coverage": coverage(rows),
            "skipped": [{"scene": "anim.pov", "why": "animation"}]}


def check_page_matches(summary, page):
    """Every scene row, verdict, metric (value and text), image and coverage entry is there."""
    p = parse(page)
    assert set(p.rows) == {r["scene"] for r in summary["scenes"]}
    for row in summary["scenes"]:
        found = p.rows[row["scene"]]
        assert found["verdict"] == row["verdict"]
        if row["metrics"]:
            assert set(found["metrics"]) == set(summary["metrics"])
            for key in summary["metrics"]:
                value = row["metrics"][key]
                assert found["metrics"][key] == ("" if value is None else str(value),
                                                 format_metric(key, value)), key
        srcs = {src for src, _ in found["images"]}
        assert set(row["images"].values()) == srcs
        for src, other in found["images"]:
            if src == row["images"].get("povray"):
                assert other == row["images"]["povc"]     # the render flip
        if row["times"]:
            seconds = row["times"].get("povc_render_s")
            assert found["times"]["povc"] == ("" if seconds is None else str(seconds))
    assert p.features == [(c["feature"], c["scenes"]) for c in summary["coverage"]]
    assert p.scripts == 1
    return p


def test_page_rows_and_metrics_come_from_the_data():
    summary = sample_summary()
    check_page_matches(summary, render_html(summary))


def test_text_is_escaped():
    page = render_html(sample_summary())
    assert "<boom>" not in page and "&lt;boom&gt;" in page
    assert "<max_gradient>" not in page


def test_coverage_counts_most_first():
    cov = sample_summary()["coverage"]
    assert [(c["feature"], c["scenes"]) for c in cov] == [
        ("lathe", 2), ("expected '}' but found 'on'", 1)]
    assert cov[0]["examples"] == ["c/lathe.pov", "d/lathe2.pov"] and cov[0]["kind"] == "keyword"


def test_coverage_markdown():
    md = coverage_markdown(sample_summary())
    lines = md.splitlines()
    assert lines[0].startswith("| First unsupported feature |")
    assert lines[2] == "| `lathe` | keyword | 2 | c/lathe.pov, d/lathe2.pov |"
    assert "6 scenes: 1 match, 1 render but differ, 3 cannot be parsed yet." in md


def test_write_report_files_agree(tmp_path):
    summary = sample_summary()
    page = write_report(summary, tmp_path / "r")
    assert page == tmp_path / "r" / "index.html"
    stored = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert stored == summary
    check_page_matches(stored, page.read_text())


def test_exit_status():
    rows = sample_summary()["scenes"]
    assert exit_status(rows) == 2
    assert exit_status([r for r in rows if r["verdict"] == "pass"]) == 0
    assert exit_status([_row("w", "warning"), _row("p", "pass")]) == 1


def test_an_animation_row_has_a_strip_of_its_frames():
    summary = sample_summary()
    frames = [{"frame": n, "clock": c, "verdict": v, "message": "", "times": {},
               "metrics": {"pct_within_2_255": pct},
               "images": {"povray": f"scenes/m/povray{n:02d}.png",
                          "povc": f"scenes/m/povc{n:02d}.png"}}
              for n, c, v, pct in ((1, 0.0, "pass", 100.0), (6, 0.5, "fail", 97.5),
                                   (10, 1.0, "pass", 99.95))]
    worst = dict(summary["scenes"][1]["metrics"], pct_within_2_255=97.5)
    summary["scenes"].append(_row("g/movie.pov", "fail", worst, animation=True,
                                  frames=frames, images=frames[1]["images"]))
    page = render_html(summary)
    check_page_matches(summary, page)
    strip = page[page.index('<tr class="frames" data-scene="g/movie.pov"'):]
    strip = strip[:strip.index("</tr>")]
    for f in frames:
        assert (f'data-frame="{f["frame"]}" data-value="{f["metrics"]["pct_within_2_255"]}" '
                f'data-verdict="{f["verdict"]}"') in strip
        assert f'src="{f["images"]["povray"]}" data-other="{f["images"]["povc"]}"' in strip
    assert "(1 of them animations" in coverage_markdown(summary)
