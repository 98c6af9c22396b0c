"""The fuzzer (compare/fuzz.py): its oracle, its repeatability, and short runs of it."""
import random
from pathlib import Path

import numpy as np
import pytest

from compare import fuzz
from compare.images import write_uint8

REGRESSIONS = sorted((Path(__file__).parent / "fuzz_regressions").glob("*.pov"))


def _judge(code, err, out, seconds=1.0, peak=100.0):
    return fuzz.judge(code, err, out, seconds, peak, timeout=40, memory_mb=4096)[0]


def test_oracle_classifies_each_failure(tmp_path):
    """Every kind of failure the contract names is told apart; a placed error is fine."""
    missing = tmp_path / "none.exr"
    assert _judge(1, "scene.pov:3:7: expected '}'\n", missing) == "ok"
    assert _judge(1, "povc: +W needs a positive whole number, got 'x'\n", missing) == "ok"
    assert _judge(1, "povc: internal error (ZeroDivisionError: ...)\n", missing) == "no-place"
    assert _judge(1, "<unknown>:0:0: a pigment_map needs at least one entry\n", missing) == "no-place"
    assert _judge(1, "Traceback (most recent call last):\n", missing) == "no-place"
    assert _judge(-11, "", missing) == "signal-or-crash"
    assert _judge(-9, "", missing, seconds=40.0) == "hang"
    assert _judge(0, "", missing, peak=5000.0) == "memory"
    assert _judge(1, "FUZZ-FORBIDDEN-READ /x/secret.inc\n", missing) == "read-outside"
    assert _judge(1, f"a.pov:1:1: unknown identifier '{fuzz.SECRET_TEXT}'\n", missing) == "read-outside"
    assert _judge(0, "", missing) == "no-image"
    good = tmp_path / "good.png"
    write_uint8(good, np.zeros((2, 2, 3), np.uint8))
    assert _judge(0, "", good) == "ok"


def test_mutations_are_repeatable(tmp_path):
    """The same seed gives the same cases (a failure can be found again)."""
    text = fuzz.seed_scenes()[0].read_text()
    secret = tmp_path / "secret" / "secret.inc"
    a = [fuzz.mutate(text, random.Random(7), secret, tmp_path) for _ in range(3)]
    b = [fuzz.mutate(text, random.Random(7), secret, tmp_path) for _ in range(3)]
    assert a == b and any(m != text for m in a)


def test_shrink_keeps_the_failing_line():
    lines = "\n".join(f"line {i}" for i in range(40)) + "\nBAD\n" + "\n".join(f"x {i}" for i in range(9))
    assert fuzz.shrink(lines, lambda t: "BAD" in t) == "BAD"


def test_short_parse_run_finds_nothing(tmp_path):
    """120 mutated scenes through the parser (in this process): no error without a place."""
    summary = fuzz.run(cases=120, seed=11, out=tmp_path, parse_only_mode=True, log=lambda *_: None)
    assert summary["cases"] == 120 and summary["failures"] == [], summary["failures"]


def test_short_render_run_finds_nothing(tmp_path):
    """A few mutated scenes rendered in their own processes: the whole contract holds."""
    summary = fuzz.run(cases=4, seed=5, out=tmp_path, timeout=60, log=lambda *_: None)
    assert summary["failures"] == [], summary["failures"]
    assert 0 < summary["peak_memory_mb"] < 4096


@pytest.mark.parametrize("scene", REGRESSIONS, ids=[p.stem for p in REGRESSIONS])
def test_kept_regressions(scene):
    """Every failure a fuzzing run kept (tests/fuzz_regressions/) now parses within the contract."""
    assert fuzz.parse_only(scene.read_text(), str(scene)) == ("ok", "")
