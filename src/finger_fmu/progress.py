"""A one-line progress bar on standard error for the jobs that take seconds (co-simulation, GIF, simulate): how
much of a known total (simulated seconds, frames) is done.  A sweep's progress, counted in cases with its failures
and the time left, and logged where stderr is no terminal, is sweep/progress.py's SweepProgress.

Drawn only when stderr is a terminal (a log file or a pipe gets no carriage-return lines), at most 10 times a
second, and cleared at the end.
"""

from __future__ import annotations

import sys
import time


class ProgressBar:
    """bar = ProgressBar("co-simulation", total=5.0, unit=" s"); bar(2.5); ...; bar.done()."""

    def __init__(self, label: str, total: float, unit: str = "", stream=None, enabled: bool | None = None):
        self.label, self.total, self.unit = label, float(total), unit
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = (
            (self.stream.isatty() if hasattr(self.stream, "isatty") else False) if enabled is None else enabled
        )
        self._shown = 0.0
        self._start = time.monotonic()

    def __call__(self, done: float) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        if now - self._shown < 0.1 and done < self.total:
            return
        self._shown = now
        fraction = min(max(done / self.total, 0.0), 1.0) if self.total > 0 else 1.0
        bar = "#" * int(30 * fraction)
        self.stream.write(f"\r{self.label} [{bar:<30}] {done:g}/{self.total:g}{self.unit} {now - self._start:.0f} s ")
        self.stream.flush()

    def done(self) -> None:
        """Clear the line (the caller prints its own summary)."""
        if self.enabled and self._shown:
            self.stream.write("\r" + " " * (len(self.label) + 60) + "\r")
            self.stream.flush()
