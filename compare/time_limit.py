"""A cluster unit's time limit: the unit runs in a forked child, killed at its deadline.

A Dask worker cannot stop a task that hangs (a thread cannot be
interrupted inside compiled code), so a unit with a time limit runs in a
child forked from the worker: the child inherits the worker's loaded povc
(no start-up cost), sends its answer back pickled through a pipe and
exits.  At the deadline the child and everything it started are killed
(its temporary files with it) and :class:`UnitTimeout` is raised; a child that dies or raises gives
:class:`UnitFailed`.  Both name the worker, so :func:`compare.cluster.run_units`
can try the unit again on another one.
"""
from __future__ import annotations

import contextlib
import ctypes
import os
import pickle
import select
import shutil
import signal
import tempfile
import time
import traceback
from typing import Callable

_PR_SET_PDEATHSIG = 1      # prctl(2)


class UnitTimeout(RuntimeError):
    """The unit ran past its time limit on ``worker`` and was killed."""

    def __init__(self, worker: str | None, seconds: float):
        super().__init__(worker, seconds)
        self.worker, self.seconds = worker, seconds

    def __str__(self) -> str:
        return f"ran past its time limit of {self.seconds:g}s"


class UnitFailed(RuntimeError):
    """The unit raised, or its process died, on ``worker``; ``text`` says how, in one line."""

    def __init__(self, worker: str | None, text: str):
        super().__init__(worker, text)
        self.worker, self.text = worker, text

    def __str__(self) -> str:
        return self.text


def _child(function: Callable, args: tuple, channel: int) -> None:
    """In the forked child: ``function(*args)``'s answer (or its error) down ``channel``; exit."""
    code = 0
    try:
        try:
            answer = ("ok", function(*args))
        except BaseException as e:              # noqa: BLE001 -- everything goes back
            last = traceback.format_exception_only(type(e), e)[-1].strip()
            answer = ("raised", last)
        data = pickle.dumps(answer, protocol=pickle.HIGHEST_PROTOCOL)
        view = memoryview(data)
        while view:
            view = view[os.write(channel, view):]
    except BaseException:                       # noqa: BLE001 -- nothing may escape a fork
        code = 1
    finally:
        os._exit(code)


def _die_with_parent() -> None:
    """Linux: the child is killed when the worker that forked it dies (no orphan left
    hanging); elsewhere nothing (the worker's own shutdown then leaves it to finish)."""
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)


def _kill(pid: int) -> None:
    """The child and its process group (the tracer's forked helpers), killed and reaped."""
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(pid, signal.SIGKILL)
    with contextlib.suppress(ProcessLookupError):
        os.kill(pid, signal.SIGKILL)
    with contextlib.suppress(ChildProcessError):
        os.waitpid(pid, 0)


def within(seconds: float, worker: str | None, function: Callable, *args):
    """``function(*args)`` run in a forked child, its answer; :class:`UnitTimeout` when it
    takes more than ``seconds``, :class:`UnitFailed` when it raises or its process dies
    (``worker`` names where, for the messages and the retry)."""
    scratch = tempfile.mkdtemp(prefix="povc-unit-")
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:                                # the child
        os.close(read_end)
        with contextlib.suppress(OSError):
            os.setpgid(0, 0)
        _die_with_parent()
        tempfile.tempdir = scratch              # what it leaves there goes, killed or not
        _child(function, args, write_end)
    os.close(write_end)
    deadline = time.monotonic() + seconds
    chunks = []
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise UnitTimeout(worker, seconds)
            ready, _, _ = select.select([read_end], [], [], left)
            if ready:
                chunk = os.read(read_end, 1 << 20)
                if not chunk:
                    break
                chunks.append(chunk)
    finally:
        os.close(read_end)
        _kill(pid)
        shutil.rmtree(scratch, ignore_errors=True)
    try:
        status, value = pickle.loads(b"".join(chunks))
    except (pickle.UnpicklingError, EOFError, ValueError):
        raise UnitFailed(worker, "its process died without answering") from None
    if status != "ok":
        raise UnitFailed(worker, value)
    return value
