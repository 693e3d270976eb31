"""A live status line for a running solve.

A solve runs for up to its timeout (two minutes by default) and used to print nothing until it
ended. The solver records what it is doing on a :class:`SolveProgress` (a few attribute writes:
the phase, and it hands over its result and refiner, whose counters it updates anyway), and
:func:`progress_bar` shows it on the terminal from a ticker thread, so the planning and
refinement loops pay nothing for the display and nothing at all when there is none.
"""
from __future__ import annotations

import threading
import time
from contextlib import contextmanager
from typing import IO, Iterator


class SolveProgress:
    """What a running solve is doing: written by the solver, read by a display.

    ``phase`` is one of ``abstraction``, ``task planning``, ``refining``, ``replanning``,
    ``validating`` and ``done``; ``result`` and ``refiner`` are the solve's own (plans tried, replans, the step
    being refined, samples drawn)."""

    def __init__(self) -> None:
        self.phase = "abstraction"
        self.result = None
        self.refiner = None

    def status(self) -> str:
        parts = [self.phase]
        if self.result is not None:
            parts.append(f"{self.result.plans_tried} plans, {self.result.replans} replans")
        if self.refiner is not None:
            i, n = self.refiner.at
            if n:
                parts.append(f"step {i + 1}/{n}")
            parts.append(f"{self.refiner.stats.samples} samples")
        return "; ".join(parts)


@contextmanager
def progress_bar(progress: SolveProgress, seconds: float, enabled: bool, file: IO[str] | None = None,
                 interval: float = 0.5) -> Iterator[None]:
    """Show ``progress`` as a bar of elapsed seconds out of ``seconds`` while the block runs
    (on ``file``, default stderr), refreshed every ``interval`` s; nothing if not ``enabled``."""
    if not enabled:
        yield
        return
    from tqdm import tqdm

    bar = tqdm(total=max(1, round(seconds)), desc=progress.status(), unit="s", file=file, leave=False,
               bar_format="solve {n}/{total} s |{bar:20}| {desc}")
    stop = threading.Event()
    t0 = time.monotonic()

    def tick() -> None:
        while not stop.wait(interval):
            bar.n = min(round(time.monotonic() - t0), bar.total)
            bar.set_description_str(progress.status(), refresh=True)

    ticker = threading.Thread(target=tick, name="solve-progress", daemon=True)
    ticker.start()
    try:
        yield
    finally:
        stop.set()
        ticker.join()
        bar.close()
