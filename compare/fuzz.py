"""A fuzzer for povc: mutated scenes through the parser and the renderer, judged by issue 21's
contract.

    python -m compare.fuzz --seconds 1800 [--seed 1] [--jobs 2] [--out out/fuzz]
    python -m compare.fuzz --cases 300 --parse-only        (in this process: fast, no renders)

Each case is one of the project's scenes (``scenes/*.pov``) changed by a few
mutations chosen by a seeded random stream (so a run is repeatable): tokens
deleted, repeated or swapped, numbers replaced by extreme ones (0, -1, 1e308,
1e-320, 1/0 ...), adversarial snippets inserted (deep nesting, endless loops,
huge arrays, reads of a secret file outside the permitted folders), the text
cut short.  Every case is rendered at 16x12 by ``povc render`` in its own
process, and must:

* exit 0 with a finite image, or 1 with a ``FILE:LINE:COL: message`` (or a
  one-line ``povc: ...`` message), never an internal error, a traceback or a signal;
* end within ``--timeout`` seconds (the parse is given ``Max_Parse_Seconds`` below it);
* stay under ``--memory-mb`` of peak resident memory;
* never open the secret file (an audit hook in the child reports every open of it),
  and never print its contents.

A failing case is shrunk (lines dropped while it still fails the same way) and kept
under ``--out`` (and, with ``--keep``, as a regression scene in ``tests/fuzz_regressions/``).
"""
from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import random
import re
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sdl import SceneError, parse_text
from sdl.limits import Limits

from .images import read_image

ROOT = Path(__file__).resolve().parent.parent
SECRET_TEXT = "povc_fuzz_secret_token"

# Replacement numbers: the edges of doubles, zeros, negatives, and expressions that overflow.
EXTREMES = ["0", "-1", "-0.0", "1e308", "-1e308", "1e-320", "1e400", "1e308*10", "(1/0)", "(0/0)",
            "2147483648", "1e9", "0.5", "100000"]

# Snippets inserted between statements: what the fuzzing of issue 21 found, and more.
SNIPPETS = [
    "#while (true) #end", "#for (I, 0, 1, 1e-320) #end", "#for (I, 0, 1e300) #end",
    "#macro FZ(N) #if (N > 0) FZ(N-1) FZ(N-1) #end #end FZ(40)",
    "#declare FZA = array[1e9];", "#declare FZA = array[100000][100000];",
    '#declare FZS = "a"; #while (true) #declare FZS = concat(FZS, FZS); #end',
    '#while (true) #debug "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\\n" #end',
    "union { " * 600 + "sphere { 0, 1 }" + " }" * 600,
    "isosurface { function { 1/0 } }", "height_field { function 100000, 100000 { x } }",
    "sphere { 0, 1 pigment { rgbf 0.9 } interior { ior 0 } }",
    "sphere { 0, 1 finish { specular 1 roughness 0 } }",
    "global_settings { max_trace_level 1e300 }", "global_settings { assumed_gamma -2 }",
    "fog { distance -1 rgb 1 }", "fog { fog_type 2 distance 1 fog_alt 0 rgb 1 }",
    "background { rgb 1e308*10 }", "light_source { <0, 5, -5> rgb 1e308 }",
    "sphere { 0, 1 pigment { gradient x frequency 1e308 } }", "sphere { 0, 1 scale 0 }",
    '#include "{secret}"', '#declare FZV = #include "{secret}"', 'height_field { png "{secret}" }',
    '#include "{secret_relative}"', "sphere { 0, 1 pigment { gradient x pigment_map { } } }",
    "julia_fractal { <-0.083, 0, -0.83, -0.025> max_iteration 1e9 }",
    "isosurface { function { x*x + y*y + z*z - 1 } max_gradient 1e308 contained_by { box { -2, 2 } } }",
    "sphere { 0, 0 }", "difference { box { -1, 1 } sphere { 0, 0 } }", "ovus { 0, 0 }",
    "blob { sphere { 0, 0, 1 } }", "box { 0, 1 matrix <0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> }",
]

_TOKEN = re.compile(r'"[^"\n]*"|[A-Za-z_][A-Za-z0-9_]*|\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+|\S')
_NUMBER = re.compile(r"\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+")


def seed_scenes() -> list[Path]:
    return sorted((ROOT / "scenes").glob("*.pov"))


def mutate(text: str, rng: random.Random, secret: Path, case_dir: Path) -> str:
    """``text`` changed by one to three mutations."""
    for _ in range(rng.randint(1, 3)):
        tokens = _TOKEN.findall(text)
        kind = rng.choice(["number", "number", "snippet", "snippet", "delete", "repeat", "swap", "cut"])
        if kind == "snippet" or not tokens:
            snippet = rng.choice(SNIPPETS).replace("{secret}", str(secret)).replace(
                "{secret_relative}", os.path.relpath(secret, case_dir))
            lines = text.split("\n")
            at = rng.randrange(len(lines) + 1)
            text = "\n".join(lines[:at] + [snippet] + lines[at:])
        elif kind == "number":
            numbers = list(_NUMBER.finditer(text))
            if numbers:
                m = rng.choice(numbers)
                text = text[:m.start()] + rng.choice(EXTREMES) + text[m.end():]
        elif kind == "cut":
            text = text[:rng.randrange(len(text) + 1)]
        else:
            i = rng.randrange(len(tokens))
            if kind == "delete":
                tokens[i] = ""
            elif kind == "repeat":
                tokens[i] = " ".join([tokens[i]] * rng.randint(2, 50))
            else:
                j = rng.randrange(len(tokens))
                tokens[i], tokens[j] = tokens[j], tokens[i]
            text = " ".join(tokens)      # comments and line breaks are lost: also a mutation
    return text


# The child: an audit hook reports every open of the secret folder, then povc runs.
_CHILD = """
import sys
secret = sys.argv.pop(1)
def hook(event, args):
    if event == "open" and isinstance(args[0], str) and args[0].startswith(secret):
        sys.stderr.write("FUZZ-FORBIDDEN-READ " + args[0] + "\\n")
sys.addaudithook(hook)
from compare.cli import main
sys.exit(main(sys.argv[1:]))
"""

# A message with a place: FILE:LINE:COL: with a line of at least 1.
_PLACED = re.compile(r"^\S.*:[1-9]\d*:\d+: ", re.MULTILINE)


@dataclass
class Outcome:
    verdict: str            # "ok" or the kind of failure
    detail: str
    seconds: float
    peak_mb: float


def run_case(scene: Path, out: Path, secret_dir: Path, *, timeout: float, memory_mb: float) -> Outcome:
    """Render one case in its own process and judge it."""
    cmd = [sys.executable, "-c", _CHILD, str(secret_dir), "render", str(scene), "+W16", "+H12",
           "-o", str(out), f"+L{ROOT / 'scenes'}", f"Max_Parse_Seconds={max(1.0, timeout - 15):g}"]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])))
    env.pop("POVC_DEBUG", None)
    start = time.monotonic()
    with tempfile.TemporaryFile() as err_file:
        proc = subprocess.Popen(cmd, cwd=scene.parent, env=env, stdout=subprocess.DEVNULL, stderr=err_file,
                                start_new_session=True)
        while True:                       # wait4: the child's own peak memory with its status
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() - start > timeout:
                os.killpg(proc.pid, 9)    # its forked render workers too
                _, status, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(0.05)
        proc.returncode = code = os.waitstatus_to_exitcode(status)
        seconds = time.monotonic() - start
        size = err_file.seek(0, os.SEEK_END)
        err_file.seek(0)
        head = err_file.read(100_000)
        if size > 200_000:             # #debug may print megabytes: the error is at the end
            err_file.seek(size - 100_000)
        err = (head + (err_file.read(100_000) if size > 100_000 else b"")).decode("utf-8", "replace")
    peak_mb = usage.ru_maxrss / 1024
    verdict, detail = judge(code, err, out, seconds, peak_mb, timeout=timeout, memory_mb=memory_mb)
    return Outcome(verdict, detail, seconds, peak_mb)


def judge(code, err, out: Path, seconds, peak_mb, *, timeout, memory_mb) -> tuple[str, str]:
    """Issue 21's contract for one finished case: ("ok", "") or (failure kind, detail)."""
    first = next((line for line in err.splitlines() if line.strip()), "")
    if "FUZZ-FORBIDDEN-READ" in err or SECRET_TEXT in err:
        return "read-outside", first
    if seconds >= timeout:
        return "hang", f"killed after {seconds:.0f} s"
    if code not in (0, 1):
        return "signal-or-crash", f"exit status {code}: {first}"
    if "Traceback" in err or "internal error" in err:
        return "no-place", next((line for line in err.splitlines() if "internal error" in line), first)
    if peak_mb > memory_mb:
        return "memory", f"peak {peak_mb:.0f} MB"
    if code == 1 and not (_PLACED.search(err) or err.startswith("povc: ")):
        return "no-place", first
    if code == 0:
        if not out.exists():
            return "no-image", first
        if not np.all(np.isfinite(read_image(out))):
            return "nan-pixels", str(out)
        if "NaN or infinite" in err:
            return "nan-pixels", first
    return "ok", ""


def shrink(text: str, still_fails) -> str:
    """Drop lines (halves, then single lines) while ``still_fails(text)`` holds."""
    lines = text.split("\n")
    size = max(1, len(lines) // 2)
    while size >= 1:
        i, changed = 0, False
        while i < len(lines):
            trial = lines[:i] + lines[i + size:]
            if trial and still_fails("\n".join(trial)):
                lines, changed = trial, True
            else:
                i += size
        size = size // 2 if not changed or size > 1 else 0
    return "\n".join(lines)


def parse_only(text: str, name: str) -> tuple[str, str]:
    """The parser's side of the contract in this process: ("ok", "") or ("no-place", error)."""
    messages = io.StringIO()
    try:
        with contextlib.redirect_stderr(messages):
            parse_text(text, name, width=16, height=12, library_paths=[str(ROOT / "scenes")],
                       max_loop_iterations=200_000,
                       limits=Limits(parse_seconds=5.0, macro_calls=20_000,
                                     array_elements=1_000_000, debug_bytes=10_000))
    except SceneError as e:
        if SECRET_TEXT in str(e) or SECRET_TEXT in messages.getvalue():
            return "read-outside", str(e)
        return ("ok", "") if e.line > 0 else ("no-place", str(e))
    except Exception as e:              # what the contract forbids: an error without a place
        return "no-place", f"{type(e).__name__}: {e}"
    return ("read-outside", "the secret was printed") if SECRET_TEXT in messages.getvalue() else ("ok", "")


def run(*, seconds=None, cases=None, seed=1, timeout=40.0, memory_mb=4096.0, out=Path("out/fuzz"),
        keep=False, parse_only_mode=False, log=print) -> dict:
    """Fuzz until ``seconds`` pass or ``cases`` cases ran; returns the summary (also summary.json)."""
    rng = random.Random(seed)
    seeds = seed_scenes()
    out = Path(out).resolve()
    work = Path(tempfile.mkdtemp(prefix="povc-fuzz-", dir="/var/tmp" if os.path.isdir("/var/tmp") else None))
    case_dir, secret_dir = work / "cases", work / "secret"
    case_dir.mkdir()
    secret_dir.mkdir()
    secret = secret_dir / "secret.inc"
    secret.write_text(SECRET_TEXT + "\n")
    out.mkdir(parents=True, exist_ok=True)
    counts: dict[str, int] = {}
    failures, peak, slowest, started, n = [], 0.0, 0.0, time.monotonic(), 0
    while (cases is None or n < cases) and (seconds is None or time.monotonic() - started < seconds):
        source = rng.choice(seeds)
        text = mutate(source.read_text(errors="replace"), rng, secret, case_dir)
        name = f"case{n:05d}"
        scene = case_dir / f"{name}.pov"
        scene.write_text(text)
        if parse_only_mode:
            verdict, detail = parse_only(text, str(scene))
            outcome = Outcome(verdict, detail, 0.0, 0.0)
        else:
            outcome = run_case(scene, case_dir / f"{name}.exr", secret_dir, timeout=timeout, memory_mb=memory_mb)
        peak, slowest = max(peak, outcome.peak_mb), max(slowest, outcome.seconds)
        counts[outcome.verdict] = counts.get(outcome.verdict, 0) + 1
        if outcome.verdict != "ok":
            log(f"{name} ({source.name}): {outcome.verdict}: {outcome.detail}")
            small = _shrunk(text, outcome.verdict, scene, secret_dir, timeout, memory_mb, parse_only_mode)
            (out / f"{name}_{outcome.verdict}.pov").write_text(small)
            if keep:
                regressions = ROOT / "tests" / "fuzz_regressions"
                regressions.mkdir(exist_ok=True)
                (regressions / f"{outcome.verdict}_{seed}_{n}.pov").write_text(small)
            failures.append({"case": name, "seed_scene": source.name, "verdict": outcome.verdict,
                             "detail": outcome.detail[:500]})
        for leftover in case_dir.glob(f"{name}.*"):
            leftover.unlink()
        n += 1
    summary = {"seed": seed, "cases": n, "seconds": round(time.monotonic() - started, 1),
               "verdicts": counts, "peak_memory_mb": round(peak, 1), "slowest_case_s": round(slowest, 1),
               "timeout_s": timeout, "memory_limit_mb": memory_mb, "failures": failures}
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary


def _shrunk(text, verdict, scene, secret_dir, timeout, memory_mb, parse_only_mode) -> str:
    """The failing case made smaller (in-process cases only: a render per trial is too slow
    for hangs, so those are kept whole)."""
    if not parse_only_mode:
        return text
    return shrink(text, lambda t: parse_only(t, str(scene))[0] == verdict)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m compare.fuzz", description=__doc__.split("\n")[0])
    parser.add_argument("--seconds", type=float, help="run this long (default: 60 unless --cases)")
    parser.add_argument("--cases", type=int, help="run this many cases")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=40.0, help="seconds a case may take (40)")
    parser.add_argument("--memory-mb", type=float, default=4096.0, help="peak memory a case may use (4096)")
    parser.add_argument("--out", default="out/fuzz", help="failing cases and summary.json (out/fuzz)")
    parser.add_argument("--keep", action="store_true", help="also keep failures in tests/fuzz_regressions/")
    parser.add_argument("--parse-only", action="store_true", help="only parse, in this process (fast)")
    args = parser.parse_args(argv)
    seconds = args.seconds if args.seconds is not None or args.cases is not None else 60.0
    summary = run(seconds=seconds, cases=args.cases, seed=args.seed, timeout=args.timeout,
                  memory_mb=args.memory_mb, out=Path(args.out), keep=args.keep,
                  parse_only_mode=args.parse_only)
    print(f"fuzz: {summary['cases']} cases in {summary['seconds']} s: {summary['verdicts']}; peak memory "
          f"{summary['peak_memory_mb']} MB, slowest {summary['slowest_case_s']} s -> {args.out}/summary.json")
    return 0 if not summary["failures"] else 2


if __name__ == "__main__":
    sys.exit(main())
