"""Where work runs: here (``--jobs N``) or on a Dask distributed cluster (``--cluster``).

``--cluster ADDRESS`` (or ``$POVC_CLUSTER``) sends units of work to a
running Dask scheduler (``dask scheduler`` on one machine, ``dask worker
tcp://HOST:8786`` on each of the others); ``--cluster local:N`` starts a
local cluster of N worker processes for trying it out.  Dask is an
optional extra (``pip install 'povc[cluster]'``): without it everything but
``--cluster`` works.

:func:`run_units` hands units (a module-level function and its arguments,
see :mod:`compare.units`) to the cluster and gives each result to a
callback as it arrives, with a progress bar over all of them (units done,
failed and running, per worker).  Faults: a unit that raises or runs past
its time limit (:attr:`Unit.timeout`, :mod:`compare.time_limit`) is tried
:data:`RETRIES` more times, on workers that have not tried it; a unit whose
worker dies is moved to another worker by the scheduler, until it has killed
``distributed.scheduler.allowed-failures`` workers (:data:`ALLOWED_FAILURES`
on a local cluster; the scheduler's own setting elsewhere).  Then it is
reported as failed, never dropped.
"""
from __future__ import annotations

import contextlib
import logging
import os
import re
import sys
import uuid
from dataclasses import dataclass
from typing import Callable

from .time_limit import UnitFailed, UnitTimeout, within

ENVIRONMENT = "POVC_CLUSTER"
RETRIES = 2               # more tries of a unit that raised
ALLOWED_FAILURES = 2      # workers a unit may take down with it on a local cluster
CONNECT_SECONDS = float(os.environ.get("POVC_CLUSTER_TIMEOUT", "10"))
_LOCAL = re.compile(r"^local:(\d+)$")


class ClusterError(RuntimeError):
    """The cluster cannot be reached or used (one line for the user)."""


def engine():
    """Dask distributed, imported when first needed (the optional extra ``povc[cluster]``;
    importing it takes seconds, which a plain render must not pay)."""
    try:
        import distributed   # deferred: see the docstring
    except ImportError:
        raise ClusterError("--cluster needs Dask distributed: pip install 'povc[cluster]' "
                           "(or pip install dask distributed)") from None
    return distributed


def choose(jobs: int | None, cluster: str | None) -> str | None:
    """The cluster to use, or None to run here: ``--cluster``, else ``$POVC_CLUSTER``
    unless ``--jobs`` was given."""
    if cluster and jobs is not None:
        raise ClusterError("--jobs runs here and --cluster elsewhere: give one of them")
    if cluster:
        return cluster
    return (os.environ.get(ENVIRONMENT) or None) if jobs is None else None


@contextlib.contextmanager
def connected(address: str):
    """A Dask client of the cluster at ``address`` (``local:N`` starts one here)."""
    distributed = engine()
    import dask                 # deferred with distributed (engine); there when it is
    local = _LOCAL.match(address.strip())
    with contextlib.ExitStack() as stack:
        if local:
            count = int(local.group(1))
            if count < 1:
                raise ClusterError("--cluster local:N needs at least one worker")
            stack.enter_context(dask.config.set({
                "distributed.scheduler.allowed-failures": ALLOWED_FAILURES,
                # a worker holds only the units it runs: one that dies takes no others' tries
                "distributed.scheduler.worker-saturation": 1.0}))
            target = stack.enter_context(distributed.LocalCluster(
                n_workers=count, threads_per_worker=1, processes=True, dashboard_address=None,
                silence_logs=logging.CRITICAL))
        else:
            target = address.strip()
        try:
            client = stack.enter_context(distributed.Client(target, timeout=CONNECT_SECONDS))
        except (OSError, TimeoutError, ValueError, TypeError) as e:
            text = str(e).splitlines()[0] if str(e) else type(e).__name__
            raise ClusterError(f"cannot reach a Dask scheduler at {address}: {text}") from None
        yield client


@dataclass(frozen=True)
class Unit:
    """One unit of work: ``function(*args)`` on a worker; ``label`` names it in messages.

    ``timeout`` (seconds, or None for none) is its time limit: past it the
    unit is killed (:mod:`compare.time_limit`) and tried again elsewhere.
    """

    label: str
    function: Callable
    args: tuple = ()
    timeout: float | None = None


def attempt(function: Callable, timeout: float | None, *args):
    """One try of a unit on a worker: ``function(*args)``, within ``timeout`` seconds when one
    is given; a failure is raised as :class:`UnitTimeout` or :class:`UnitFailed` naming the worker."""
    worker = worker_name()
    if timeout is not None:
        return within(timeout, worker, function, *args)
    try:
        return function(*args)
    except Exception as e:  # noqa: BLE001 -- any error is the unit's, tried again elsewhere
        text = str(e).strip().splitlines()
        raise UnitFailed(worker, f"{type(e).__name__}: {text[0] if text else ''}".rstrip(": ")) \
            from None


def failure_text(error: BaseException) -> str:
    """A failed unit's error in one line."""
    if isinstance(error, engine().KilledWorker):
        return f"a worker died running it, {ALLOWED_FAILURES + 1} times at most (on a local cluster)"
    text = str(error).strip().splitlines()
    if isinstance(error, (UnitTimeout, UnitFailed)):
        return text[0] if text else type(error).__name__
    return f"{type(error).__name__}: {text[0] if text else ''}".rstrip(": ")


class _Bar:
    """Units done, failed and running, and who did them, on a terminal's stderr."""

    def __init__(self, enabled: bool, total: int, desc: str):
        self.bar, self.failed, self.by_worker = None, 0, {}
        if enabled and total and hasattr(sys.stderr, "isatty") and sys.stderr.isatty():
            from tqdm import tqdm   # deferred: ~30-50 ms, only for a bar on a terminal
            self.bar = tqdm(total=total, desc=desc, file=sys.stderr, unit="unit", leave=False)

    def step(self, worker: str | None, failed: bool, running: dict) -> None:
        """One more unit ended (on ``worker``); ``running``: worker -> units it runs now."""
        self.failed += failed
        if worker:
            self.by_worker[worker] = self.by_worker.get(worker, 0) + 1
        if self.bar is not None:
            who = " ".join(f"{w.rsplit(':', 1)[-1]}:{n}done/{running.get(w, 0)}running"
                           for w, n in sorted(self.by_worker.items()))
            self.bar.set_postfix_str(f"{self.failed} failed, {sum(running.values())} running; "
                                     f"{who}", refresh=False)
            self.bar.update(1)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def run_units(client, units: list[Unit], on_result: Callable, *, shared=None,
              progress: bool = False, desc: str = "units") -> None:
    """Run ``units`` on the cluster; ``on_result(index, result, error)`` as each ends.

    ``result`` is what the unit returned (a dict; its ``"worker"`` entry, if
    any, names who ran it), ``error`` None or the failure in one line.
    ``shared`` is sent to the workers once and passed as each unit's first
    argument (a scene's files, for the bands or frames of one scene).

    A unit that raised or ran past its time limit is tried :data:`RETRIES`
    more times, each on a worker that has not tried it yet while there is
    one (the scheduler's own choice among them); one whose worker died is
    moved by the scheduler itself (see the module's docstring).
    """
    engine_ = engine()
    run = uuid.uuid4().hex[:8]
    # hash=False: a fresh key each run, so a run never asks for a bundle the last one let go of
    lead = () if shared is None else (client.scatter(shared, broadcast=False, hash=False),)
    tried: dict[int, list] = {k: [] for k in range(len(units))}

    def submit(k: int):
        u = units[k]
        others = [w for w in client.scheduler_info()["workers"] if w not in tried[k]] \
            if tried[k] else []
        return client.submit(attempt, u.function, u.timeout, *lead, *u.args,
                             key=f"povc-{desc}-{run}-{k}-{len(tried[k])}", pure=False,
                             workers=others or None, allow_other_workers=False)

    futures = {submit(k): k for k in range(len(units))}
    pending = engine_.as_completed(list(futures))
    bar = _Bar(progress, len(units), desc)
    try:
        for future in pending:
            k = futures.pop(future)
            result = error = None
            if future.status == "finished":
                result = future.result()
            elif future.status == "error":
                error = future.exception()
            else:
                error = RuntimeError(f"the cluster lost it ({future.status})")
            future.release()
            if isinstance(error, (UnitTimeout, UnitFailed)):
                tried[k].append(error.worker)
                if len(tried[k]) <= RETRIES:
                    again = submit(k)
                    futures[again] = k
                    pending.add(again)
                    continue
            running = {w: len(keys) for w, keys in client.processing().items()} \
                if bar.bar is not None else {}
            if error is None:
                on_result(k, result, None)
                bar.step(result.get("worker") if isinstance(result, dict) else None, False,
                         running)
            else:
                tries = f" ({len(tried[k])} tries: {', '.join(w or '?' for w in tried[k])})" \
                    if tried[k] else ""
                on_result(k, None, f"{units[k].label}: {failure_text(error)}{tries}")
                bar.step(None, True, running)
    finally:
        bar.close()


def worker_name() -> str | None:
    """The address of the Dask worker running this unit (None outside one)."""
    try:
        return engine().get_worker().address
    except (ValueError, ClusterError):
        return None
