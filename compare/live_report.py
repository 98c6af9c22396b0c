"""A suite's report rewritten while it runs, so an interrupted run keeps what finished.

Both ways a suite runs (``--jobs N`` here, :func:`compare.suite.run_suite`;
``--cluster``, :func:`compare.cluster_jobs.run_suite`) hand each scene's
row to :meth:`LiveReport.add` once it is final; the report folder's
``summary.json`` and ``index.html`` then hold the rows finished so far, in
the suite's order, rewritten as rows arrive -- but never taking more than
:data:`WRITE_SHARE` of the run's time (a suite of thousands of scenes
rewrites a long page: then a timer writes the rows that came meanwhile
once that is due) -- and on :meth:`LiveReport.flush` (an interrupt).
``--resume`` reads that summary like a finished run's.
"""
from __future__ import annotations

import copy
import threading
import time
from pathlib import Path

from .report import write_report
from .suite import SuiteSettings, summarize

WRITE_SHARE = 0.05   # the most of a run's time rewriting its report may take


class LiveReport:
    """The report of the rows finished so far (``add`` each, in any order)."""

    def __init__(self, settings: SuiteSettings, *, skipped=(), command=None,
                 share: float = WRITE_SHARE):
        self.settings, self.skipped, self.command = settings, skipped, command
        self.share, self.start = share, time.perf_counter()
        self.rows: dict[int, dict] = {}
        self.written = None          # monotonic time the last write ended
        self.cost = 0.0              # seconds the last write took
        self.dirty = False
        self.lock = threading.Lock()
        self.timer = None

    def add(self, index: int, row: dict) -> None:
        """Scene ``index``'s row is final: keep a copy, and write the report now or when due."""
        with self.lock:
            self.rows[index] = copy.deepcopy(row)
            self.dirty = True
            wait = 0.0 if self.written is None else \
                self.written + self.cost / self.share - time.monotonic()
            if wait <= 0:
                self._write()
            elif self.timer is None:
                self.timer = threading.Timer(wait, self.flush)
                self.timer.daemon = True
                self.timer.start()

    def flush(self) -> None:
        """Write the report of the rows kept so far, now (nothing new: nothing written)."""
        with self.lock:
            self._write()

    def close(self) -> None:
        """Write no more (the run's own report follows): a pending timer is cancelled."""
        with self.lock:
            if self.timer is not None:
                self.timer.cancel()
                self.timer = None
            self.dirty = False

    def _write(self) -> None:
        if self.timer is not None:
            self.timer.cancel()
            self.timer = None
        if not self.dirty:
            return
        begun = time.monotonic()
        rows = [self.rows[k] for k in sorted(self.rows)]
        write_report(summarize(rows, self.settings, start=self.start, skipped=self.skipped,
                               command=self.command), Path(self.settings.report))
        self.written, self.dirty = time.monotonic(), False
        self.cost = self.written - begun
