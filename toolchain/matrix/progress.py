"""Progress while the matrix runs: a rich progress bar on a terminal, plain lines otherwise.

A run has phases (compile + render, then judging); `start` begins one, ending the bar of the one
before, so the output keeps moving until the reports are written."""
from __future__ import annotations

import sys
import time


class Progress:
    def __init__(self, enabled: bool = True, stream=None):
        self.stream = stream or sys.stdout
        self.enabled = enabled
        self.tty = enabled and hasattr(self.stream, "isatty") and self.stream.isatty()
        self._bar = None
        self._task = None
        self.done = 0
        self.total = 0
        self.every_s = 0.0
        self._last = 0.0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()

    def start(self, total: int, what: str, every_s: float = 0.0) -> None:
        """Begin a phase of `total` steps (ends the previous phase's bar). Without a terminal, a step
        prints a line only `every_s` seconds after the last one (and always the phase's last step),
        so many small steps do not flood a CI log."""
        self.stop()
        self.total, self.done, self.every_s, self._last = total, 0, every_s, 0.0
        if not self.enabled:
            return
        if self.tty:
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress as Bar, TextColumn, TimeElapsedColumn

            self._bar = Bar(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                            console=Console(file=self.stream), transient=True)
            self._bar.start()
            self._task = self._bar.add_task(what, total=total)
        else:
            self.line(f"prism matrix: {what} ({total} steps)")

    def advance(self, message: str) -> None:
        self.done += 1
        if not self.enabled:
            return
        if self._bar is not None:
            self._bar.update(self._task, advance=1, description=message)
        elif self.done == self.total or time.monotonic() - self._last >= self.every_s:
            self._last = time.monotonic()
            self.line(f"[{self.done}/{self.total}] {message}")

    def line(self, text: str) -> None:
        if not self.enabled:
            return
        if self._bar is not None:
            self._bar.console.print(text, markup=False, highlight=False)
        else:
            print(text, file=self.stream, flush=True)

    def stop(self) -> None:
        if self._bar is not None:
            self._bar.stop()
            self._bar = None
