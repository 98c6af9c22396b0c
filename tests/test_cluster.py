"""Suites, stills and frames on a Dask cluster: the same results as one process.

One local cluster of two worker processes (one thread each) serves the
module's tests; it is small, so the tests stay light on a shared machine.
"""
from __future__ import annotations

import json
import os
import signal
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from compare import cli, cluster, cluster_jobs
from compare.band_store import BandStore, fingerprint
from compare.bundle import BundleError, SceneBundle, pack, unpacked
from compare.discover import SceneEntry
from compare.options import parse
from compare.povc import load
from compare.suite import SuiteSettings, run_suite
from tracer.bands import BAND_ROWS, assemble, band_rows, render_band, splittable
from tracer.scheduler import render_image

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"


@pytest.fixture(scope="module")
def client():
    pytest.importorskip("distributed")          # the optional extra povc[cluster]; make test has it
    with cluster.connected("local:2") as c:
        c.wait_for_workers(2, timeout=120)
        yield c


# ---- without a cluster --------------------------------------------------------

def test_bands_equal_the_whole_render_in_one_process():
    """Bands of 128 rows put together are the whole render bit for bit, +A included
    (numpy path: CSG of a glass scene; three bands, the last short)."""
    opts = parse(["+W48", "+H300", "+A0.1", "+R2"])
    model = load(SCENES / "28_glass.pov", opts)
    whole, _ = render_image(model, 48, 300, workers=1, antialias=opts.antialias_settings())
    parts = [render_band(model, 48, 300, a, b, antialias=opts.antialias_settings())[0]
             for a, b in band_rows(300)]
    assert [p.shape[0] for p in parts] == [128, 128, 44]
    assert np.array_equal(assemble(model, parts), whole)


def test_bands_refuse_what_they_cannot_split():
    with pytest.raises(ValueError, match="multiple of 128"):
        band_rows(300, 100)
    opts = parse(["+W32", "+H160"])
    model = load(SCENES / "70_media.pov", opts)
    assert not splittable(model)
    with pytest.raises(ValueError, match="media"):
        render_band(model, 32, 160, 0, BAND_ROWS)


def test_bundle_carries_includes_and_names_paths_back(tmp_path):
    """The scene's include travels; a worker's path in a message reads as the submitter's."""
    bundle = pack(SCENES / "10_include.pov", parse([]))
    names = [n for n, _ in bundle.files]
    assert names == ["0/10_include.pov", "0/inc/palette.inc"]
    with unpacked(bundle) as here:
        assert (here.scene.parent / "inc" / "palette.inc").read_bytes() == \
            (SCENES / "inc" / "palette.inc").read_bytes()
        assert here.restore(f"{here.scene}:3:4: boom") == f"{SCENES / '10_include.pov'}:3:4: boom"
        folder = here.scene.parent
    assert not folder.exists()                  # nothing left behind


def test_bundle_refuses_names_that_leave_its_folder():
    for name in ("0/../../etc/x", "/etc/x", "x"):
        with pytest.raises(BundleError):
            with unpacked(SceneBundle("s.pov", ("/a",), ((name, b""),))):
                pass


def test_where_work_runs(monkeypatch):
    monkeypatch.setenv(cluster.ENVIRONMENT, "tcp://sched:8786")
    assert cluster.choose(None, None) == "tcp://sched:8786"
    assert cluster.choose(2, None) is None                 # --jobs: here, whatever the variable
    assert cluster.choose(None, "local:2") == "local:2"
    monkeypatch.delenv(cluster.ENVIRONMENT)
    assert cluster.choose(None, None) is None
    with pytest.raises(cluster.ClusterError):
        cluster.choose(2, "local:2")


@pytest.mark.parametrize("address", ["tcp://127.0.0.1:1", "no-port-here"])
def test_bad_cluster_address_is_one_line_and_exit_1(address, monkeypatch, capsys):
    pytest.importorskip("distributed")
    monkeypatch.setattr(cluster, "CONNECT_SECONDS", 1.0)
    code = cli.main(["render", str(SCENES / "01_sphere.pov"), "+W16", "+H12", "-F",
                     "--cluster", address])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1
    assert len(err) == 1 and err[0].startswith(f"povc: cannot reach a Dask scheduler at {address}")


def test_resume_keeps_finished_scenes_and_runs_the_rest(tmp_path):
    """--resume: a scene the report's last run finished at the same options is not run again."""
    from compare.report import write_report
    from compare.suite import previous_rows

    first = [SceneEntry(SCENES / "01_sphere.pov", "01_sphere.pov")]
    settings = SuiteSettings(report=tmp_path, pov_args=("+W32", "+H24"))
    write_report(run_suite(first, settings), tmp_path)
    both = first + [SceneEntry(SCENES / "04_checker.pov", "04_checker.pov")]
    again = run_suite(both, settings, previous=previous_rows(tmp_path))
    assert [r.get("resumed", False) for r in again["scenes"]] == [True, False]
    assert [r["verdict"] for r in again["scenes"]] == ["pass", "pass"]
    other = SuiteSettings(report=tmp_path, pov_args=("+W40", "+H30"))   # other options: run again
    assert not run_suite(first, other, previous=previous_rows(tmp_path))["scenes"][0].get("resumed")


# ---- on the local cluster -----------------------------------------------------

def test_banded_still_on_the_cluster_is_the_local_render(client):
    """A still in three bands on two workers, antialiased, equals the single-process render."""
    scene = SCENES / "61_area_lights.pov"
    opts = parse(["+W64", "+H300", "+A0.1"])
    model = load(scene, opts)
    image, stats = cluster_jobs.render_still(client, scene, opts, model)
    whole, _ = render_image(model, 64, 300, workers=1, antialias=opts.antialias_settings())
    assert stats["bands"] == 3
    assert image.dtype == whole.dtype and np.array_equal(image, whole)


def test_a_banded_still_resumes_from_the_bands_an_interrupted_run_kept(client, tmp_path):
    """--resume: a band kept by the same job is taken as it is (here made black, to see it is
    not traced again); without --resume, or for another job, every band is traced."""
    scene = SCENES / "61_area_lights.pov"
    opts = parse(["+W32", "+H300"])
    model = load(scene, opts)
    whole, _ = render_image(model, 32, 300, workers=1)
    keep = tmp_path / "still.png.bands"

    def interrupted_run(job_opts):
        store = BandStore(keep, fingerprint(pack(scene, job_opts), job_opts, False))
        store.finished(band_rows(300), resume=False)
        store.keep(128, 256, np.zeros((128, 32, 4)), {"rays": 5, "supersampled_pixels": 0})

    interrupted_run(opts)
    image, stats = cluster_jobs.render_still(client, scene, opts, model, keep=keep, resume=True)
    assert stats["bands_kept"] == 1 and stats["bands"] == 3
    assert not image[128:256].any()
    assert np.array_equal(image[:128], whole[:128]) and np.array_equal(image[256:], whole[256:])
    assert not keep.exists()                                    # the image is whole: gone
    for again, resume in ((opts, False), (parse(["+W32", "+H300", "+A0.3"]), True)):
        interrupted_run(again)
        image, stats = cluster_jobs.render_still(client, scene, opts, model, keep=keep,
                                                 resume=resume)
        assert stats["bands_kept"] == 0 and np.array_equal(image, whole)


def test_frames_on_the_cluster_are_the_local_renders(client):
    """The animation hook: a frame per unit, each equal to its render here."""
    scene = SCENES / "10_include.pov"
    frames = [parse(["+W32", "+H24"]), parse(["+W40", "+H30", "+A0.3"])]
    got = {}
    cluster_jobs.render_frames(client, scene, frames, lambda k, img, info: got.update({k: img}))
    for k, opts in enumerate(frames):
        here, _ = render_image(load(scene, opts), opts.width, opts.height, workers=1,
                               antialias=opts.antialias_settings())
        assert np.array_equal(got[k], here)


def _comparable(row):
    return {k: v for k, v in row.items() if k not in ("times", "worker")}


def test_suite_on_the_cluster_matches_jobs_1(client, tmp_path):
    """Three scenes (one with an include) and a broken one: the same rows, images and
    located error as a local run with --jobs 1."""
    bad = tmp_path / "broken.pov"
    bad.write_text("camera { location <0, 0, -3> look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } \n")
    entries = [SceneEntry(SCENES / n, n) for n in ("01_sphere.pov", "10_include.pov", "04_checker.pov")]
    entries.append(SceneEntry(bad, "broken.pov"))
    args = ("+W64", "+H48")
    here = run_suite(entries, SuiteSettings(report=tmp_path / "here", pov_args=args, jobs=1))
    there = cluster_jobs.run_suite(client, entries, SuiteSettings(report=tmp_path / "there",
                                                                  pov_args=args))
    assert [r["verdict"] for r in there["scenes"]] == [r["verdict"] for r in here["scenes"]]
    assert [r["verdict"] for r in here["scenes"]] == ["pass", "pass", "pass", "unsupported"]
    assert there["scenes"][3]["message"].startswith(f"{bad}:")
    for a, b in zip(here["scenes"], there["scenes"]):
        assert _comparable(a) == _comparable(b)
        for rel in a["images"].values():
            assert (tmp_path / "here" / rel).read_bytes() == (tmp_path / "there" / rel).read_bytes()
    assert there["counts"] == here["counts"] and there["exit_status"] == here["exit_status"]


def test_povc_commands_on_a_running_scheduler(client, tmp_path, monkeypatch, capsys):
    """``povc suite`` and ``povc render`` sent to a scheduler by address ($POVC_CLUSTER)."""
    monkeypatch.setenv(cluster.ENVIRONMENT, client.scheduler.address)
    report = tmp_path / "report"
    code = cli.main(["suite", str(SCENES / "10_include.pov"), "+W32", "+H24", "--report", str(report)])
    assert code == 0 and "1 pass" in capsys.readouterr().out
    summary = json.loads((report / "summary.json").read_text())
    assert summary["settings"]["cluster"] == client.scheduler.address
    assert summary["scenes"][0]["worker"] in client.scheduler_info()["workers"]
    there, here = tmp_path / "there.png", tmp_path / "here.png"
    assert cli.main(["render", str(SCENES / "demo.pov"), "+W40", "+H140", "+A0.3", "-o", str(there)]) == 0
    assert not (tmp_path / "there.png.bands").exists()          # kept only until the image is whole
    monkeypatch.delenv(cluster.ENVIRONMENT)
    assert cli.main(["render", str(SCENES / "demo.pov"), "+W40", "+H140", "+A0.3", "-o", str(here)]) == 0
    assert there.read_bytes() == here.read_bytes()


def test_an_animation_on_the_cluster_is_the_local_one(client, tmp_path, monkeypatch, capsys):
    """``povc render`` of a 6-frame animation on a cluster (a frame per unit, each parsed at
    its own clock): every frame the local one bit for bit; ``--resume`` renders only the
    frames whose files are missing."""
    scene = SCENES / "76_animation.pov"
    args = ["+W24", "+H140", "+KFI1", "+KFF6"]
    monkeypatch.setenv(cluster.ENVIRONMENT, client.scheduler.address)
    assert cli.main(["render", str(scene), *args, "-o", str(tmp_path / "there.png")]) == 0
    monkeypatch.delenv(cluster.ENVIRONMENT)
    assert cli.main(["render", str(scene), *args, "-o", str(tmp_path / "here.png")]) == 0
    for k in range(1, 7):
        there, here = (tmp_path / f"{name}{k}.png" for name in ("there", "here"))
        assert there.read_bytes() == here.read_bytes()
    assert (tmp_path / "here1.png").read_bytes() != (tmp_path / "here6.png").read_bytes()
    for k in (2, 5):
        (tmp_path / f"there{k}.png").unlink()
    capsys.readouterr()
    assert cli.main(["render", str(scene), *args, "-o", str(tmp_path / "there.png"), "--resume",
                     "--cluster", client.scheduler.address]) == 0
    assert sorted(line.split()[1] for line in capsys.readouterr().out.splitlines()) == ["2", "5"]
    for k in (2, 5):
        assert (tmp_path / f"there{k}.png").read_bytes() == (tmp_path / f"here{k}.png").read_bytes()


def test_a_scene_error_in_an_animation_on_the_cluster_is_located(client, tmp_path, capsys):
    bad = tmp_path / "bad.pov"
    bad.write_text("camera { location <0, 0, -3> look_at 0 }\n"
                   "#if (frame_number = 2) sphere { 0, 1 pigment { rgb 1 } #end\n")
    code = cli.main(["render", str(bad), "+W16", "+H12", "+KFI1", "+KFF2", "-F",
                     "--cluster", client.scheduler.address])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1 and len(err) == 1 and err[0].startswith(f"{bad}:")


def test_robust_isosurfaces_travel_with_the_bands(client, tmp_path, monkeypatch):
    """--robust-isosurfaces on a cluster: the bands' parse uses it too (scene 26 has holes
    without it), and the picture is the local robust one."""
    scene = str(SCENES / "26_iso_max_gradient.pov")
    args = ["+W32", "+H140"]
    files = {name: tmp_path / f"{name}.png" for name in ("there", "here", "plain")}
    monkeypatch.setenv(cluster.ENVIRONMENT, client.scheduler.address)
    assert cli.main(["render", scene, *args, "--robust-isosurfaces", "-o", str(files["there"])]) == 0
    monkeypatch.delenv(cluster.ENVIRONMENT)
    assert cli.main(["render", scene, *args, "--robust-isosurfaces", "-o", str(files["here"])]) == 0
    assert cli.main(["render", scene, *args, "-o", str(files["plain"])]) == 0
    assert files["there"].read_bytes() == files["here"].read_bytes()
    assert files["here"].read_bytes() != files["plain"].read_bytes()


def _hangs_the_first_time(marker: str) -> dict:
    """A unit that hangs the first time it runs (the marker names the worker it hung on)."""
    if not os.path.exists(marker):
        Path(marker).write_text(cluster.worker_name())
        time.sleep(600)
    return {"worker": cluster.worker_name(), "answer": 7}


def _hangs() -> dict:
    time.sleep(600)


def test_a_unit_past_its_time_limit_is_tried_on_the_other_worker_then_reported(client, tmp_path):
    """A unit that hangs once is killed at its limit and finishes on the other worker; one that
    always hangs is tried three times, on both workers, and reported as timed out."""
    got = {}
    start = time.monotonic()
    marker = tmp_path / "marker"
    units = [cluster.Unit("hangs once", _hangs_the_first_time, (str(marker),), timeout=2.0),
             cluster.Unit("hangs", _hangs, timeout=1.0)]
    cluster.run_units(client, units, lambda k, result, error: got.update({k: (result, error)}))
    assert time.monotonic() - start < 30
    result, error = got[0]
    assert error is None and result["answer"] == 7
    assert result["worker"] != marker.read_text()               # not where it hung
    result, error = got[1]
    assert result is None and error.startswith("hangs: ran past its time limit of 1s (3 tries: ")
    assert all(w in error for w in client.scheduler_info()["workers"])


def test_a_band_past_its_time_limit_is_one_line_and_exit_1(client, monkeypatch, capsys):
    monkeypatch.setenv(cluster.ENVIRONMENT, client.scheduler.address)
    code = cli.main(["render", str(SCENES / "01_sphere.pov"), "+W16", "+H12", "-F",
                     "--unit-timeout", "0.001"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1
    assert len(err) == 1 and err[0].startswith("povc: rows 0-11: ran past its time limit of 0.001s")


def _sleeps(seconds: float) -> dict:
    time.sleep(seconds)
    return {"worker": cluster.worker_name(), "pid": os.getpid()}


def test_a_worker_killed_mid_run_loses_no_unit(client):
    """Six one-second units (time-limited: each in a child of its worker) on two workers; one
    worker is killed while it runs them: every unit still comes back, none is reported lost."""
    got, errors = {}, []
    pids = client.run(os.getpid)
    victim = sorted(pids.values())[0]

    def arrived(k, result, error):
        if error:
            errors.append(error)
        else:
            got[k] = result

    def kill_soon():
        time.sleep(1.5)
        os.kill(victim, signal.SIGKILL)

    killer = threading.Thread(target=kill_soon)
    killer.start()
    cluster.run_units(client, [cluster.Unit(f"u{k}", _sleeps, (1.0,), timeout=60.0)
                               for k in range(6)], arrived)
    killer.join()
    assert not errors and sorted(got) == list(range(6))
    client.wait_for_workers(2, timeout=60)                      # the nanny started another
    assert victim not in client.run(os.getpid).values()         # the worker did die


def _dies_the_first_time(marker: str) -> dict:
    """A unit whose worker is killed the first time it runs it."""
    if not os.path.exists(marker):
        Path(marker).write_text("died once")
        os.kill(os.getpid(), signal.SIGKILL)
    return {"worker": cluster.worker_name(), "answer": 42}


def _always_dies() -> dict:
    os.kill(os.getpid(), signal.SIGKILL)


def test_a_killed_workers_unit_is_retried_and_one_that_always_kills_is_reported(client, tmp_path):
    """Last of the module: the cluster may be left with fewer workers."""
    results, errors = {}, {}

    def arrived(k, result, error):
        (errors if error else results)[k] = error or result

    survivor = cluster.Unit("survivor", _dies_the_first_time, (str(tmp_path / "marker"),))
    cluster.run_units(client, [survivor], arrived, desc="faults")
    assert (tmp_path / "marker").exists()               # the first try did die
    assert results[0]["answer"] == 42 and not errors    # and the retry finished
    results.clear()
    cluster.run_units(client, [cluster.Unit("killer", _always_dies)], arrived, desc="faults")
    assert not results and "killer: a worker died running it" in errors[0]
