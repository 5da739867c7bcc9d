"""The progress of a sweep on a stream, one line: cases done of all, failed, rate and time left.

On a terminal the line is rewritten in place (at most 5 times a second); elsewhere (a CI log, a file)
a full line is written at most every 30 s, and always at the end.
"""

from __future__ import annotations

import time


class SweepProgress:
    """progress = SweepProgress(cases, stream, skipped); progress.update(ok) per finished case; progress.close()."""

    def __init__(self, total: int, stream, skipped: int = 0):
        self.total, self.stream, self.skipped = total, stream, skipped
        self.done = self.failed = 0
        self.tty = stream is not None and getattr(stream, "isatty", lambda: False)()
        self.start = self.last = time.monotonic()
        self.show(force=True)

    def update(self, ok: bool) -> None:
        self.done += 1
        self.failed += not ok
        self.show()

    def close(self) -> None:
        """The last state, as a full line."""
        self.show(force=True)
        if self.tty:
            self.stream.write("\n")

    def line(self) -> str:
        elapsed = time.monotonic() - self.start
        text = f"sweep: {self.done}/{self.total} cases done, {self.failed} failed"
        if self.skipped:
            text += f" ({self.skipped} finished before, skipped)"
        if self.done:
            rate = self.done / elapsed
            left = (self.total - self.done) / rate
            text += f", {rate:.2f} cases/s, {int(left // 3600)}:{int(left % 3600 // 60):02d}:{int(left % 60):02d} left"
        return text

    def show(self, force: bool = False) -> None:
        if self.stream is None:
            return
        now = time.monotonic()
        if not force and now - self.last < (0.2 if self.tty else 30.0):
            return
        self.last = now
        if self.tty:
            self.stream.write("\r" + self.line().ljust(100))
        else:
            self.stream.write(self.line() + "\n")
        self.stream.flush()
