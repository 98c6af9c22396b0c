"""povc's side of a suite, run in a child process so a slow or crashing scene cannot hang it.

``python -m compare.worker`` reads one JSON request per line on stdin and
answers each with one JSON line on stdout::

    {"scene": PATH, "args": [the POV-Ray switches and Declare= lines the reference gets],
     "output": PNG or null, "clock": {"clock": C, "frame_number": N, ...} or absent (a still image)}

It parses the scene with ``sdl`` (at the animation frame ``clock`` gives:
``sdl.clock.SceneClock``'s fields) and, when ``output`` is given, traces it
and writes the PNG.  The answer's ``status`` is ``ok``, ``unsupported``
(an ``sdl.SceneError``; ``message`` is its text) or ``error`` (any other
exception; ``message`` and ``traceback``).  What the scene prints
(``#debug``, warnings) comes back as ``log``.

:class:`Worker` is the parent's handle: it starts the child on first use,
kills it (and the tracer's forked helpers) when a request runs past its
time limit, and starts a fresh one for the next request.
"""
from __future__ import annotations

import contextlib
import io
import json
import os
import select
import signal
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path

import sdl
from sdl.clock import SceneClock
from tracer.image import write_image

from . import povc
from .options import parse as parse_options

LOG_LIMIT = 4000  # characters of a scene's own output kept


class WorkerTimeout(RuntimeError):
    """The request ran past its time limit; the child was killed."""


class WorkerCrash(RuntimeError):
    """The child died without answering."""


# ---- the child --------------------------------------------------------------

def handle(request: dict) -> dict:
    """Parse (and render, when asked) one scene; never raises."""
    log = io.StringIO()
    answer: dict = {"status": "ok", "parse_seconds": None, "render_seconds": None}
    start = time.perf_counter()
    try:
        opts = parse_options(request["args"])
        with contextlib.redirect_stderr(log), contextlib.redirect_stdout(log):
            try:
                clock = SceneClock(**request.get("clock") or {})
                model = povc.load(Path(request["scene"]), opts, clock=clock)
            except sdl.SceneError as e:
                answer.update(status="unsupported", message=str(e))
                return answer
            answer["parse_seconds"] = time.perf_counter() - start
            if request.get("output"):
                image, stats = povc.trace(model, opts)
                write_image(request["output"], image)
                answer["render_seconds"] = float(stats.get("seconds", 0.0))
                answer["rays"] = int(stats.get("rays", 0))
    except Exception as e:  # a povc crash: reported, not fatal to the suite
        answer.update(status="error", message=f"{type(e).__name__}: {e}",
                      traceback=traceback.format_exc(limit=-8))
    finally:
        text = log.getvalue()
        answer["log"] = text if len(text) <= LOG_LIMIT else text[:LOG_LIMIT] + "\n[...]"
    return answer


def serve() -> None:
    """Answer requests on stdin until it closes; stray output goes to stderr."""
    channel = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)  # a print() anywhere must not corrupt the answers
    sys.stdout = sys.stderr
    for line in sys.stdin:
        if line.strip():
            channel.write(json.dumps(handle(json.loads(line))) + "\n")
            channel.flush()


# ---- the parent's handle ----------------------------------------------------

class Worker:
    """A child process answering requests one at a time, restarted after a kill."""

    def __init__(self):
        self.proc = None
        self._buffer = b""
        self._stderr = None

    def _start(self) -> None:
        root = str(Path(__file__).resolve().parent.parent)
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [root, env.get("PYTHONPATH")]))
        self._stderr = tempfile.TemporaryFile()
        self._buffer = b""
        self.proc = subprocess.Popen([sys.executable, "-m", "compare.worker"],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=self._stderr, env=env, bufsize=0,
                                     start_new_session=True)

    def request(self, request: dict, timeout: float | None = None) -> dict:
        """Send one request and wait for its answer (at most ``timeout`` seconds)."""
        if self.proc is None or self.proc.poll() is not None:
            self._start()
        try:
            self.proc.stdin.write((json.dumps(request) + "\n").encode())
            self.proc.stdin.flush()
        except BrokenPipeError:
            raise WorkerCrash(self._died()) from None
        deadline = None if timeout is None else time.monotonic() + timeout
        fd = self.proc.stdout.fileno()
        while b"\n" not in self._buffer:
            left = None if deadline is None else deadline - time.monotonic()
            if left is not None and left <= 0:
                self.close()
                raise WorkerTimeout(f"povc took longer than {timeout:g}s")
            ready, _, _ = select.select([fd], [], [], left)
            if ready:
                chunk = os.read(fd, 1 << 16)
                if not chunk:
                    raise WorkerCrash(self._died())
                self._buffer += chunk
        line, self._buffer = self._buffer.split(b"\n", 1)
        return json.loads(line)

    def _died(self) -> str:
        """Why the child died: its exit status and the end of its stderr."""
        self.proc.wait()
        self._stderr.seek(0)
        tail = self._stderr.read().decode(errors="replace").strip().splitlines()[-5:]
        code = self.proc.returncode
        self.close()
        how = f"killed by signal {-code}" if code < 0 else f"exit status {code}"
        return f"povc worker died ({how})" + (": " + " | ".join(tail) if tail else "")

    def interrupt(self) -> None:
        """Kill the child and what it started, from any thread: a request waiting on it
        ends as a :class:`WorkerCrash` (the suite was interrupted)."""
        proc = self.proc
        if proc is not None and proc.returncode is None:
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.killpg(proc.pid, signal.SIGKILL)

    def close(self) -> None:
        """Stop the child and everything it started."""
        if self.proc is not None:
            if self.proc.poll() is None:
                with contextlib.suppress(ProcessLookupError, PermissionError):
                    os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()
            for stream in (self.proc.stdin, self.proc.stdout):
                with contextlib.suppress(OSError):
                    stream.close()
            self.proc = None
        if self._stderr is not None:
            self._stderr.close()
            self._stderr = None


if __name__ == "__main__":
    serve()
