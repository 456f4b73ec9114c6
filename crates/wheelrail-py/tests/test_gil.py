"""The GIL is released while a study solves: another Python thread keeps
running meanwhile."""

import threading
import time
from pathlib import Path

import wheelrail

CASE = Path("examples/mbench_curving.toml")


def test_another_thread_runs_during_a_solve():
    wheelrail.curve(CASE, columns=False)  # warm-up
    t = time.perf_counter()
    wheelrail.curve(CASE, columns=False)
    alone = time.perf_counter() - t
    done = threading.Event()

    def solve():
        wheelrail.curve(CASE, columns=False)
        done.set()

    worker = threading.Thread(target=solve)
    ticks = []
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
    worker.join()
    gaps = [b - a for a, b in zip(ticks, ticks[1:])]
    # with the GIL held through the solve, this thread would stop for about
    # the whole solve; released, it stops at most for the switch interval and
    # the conversion of the result to Python objects
    assert len(ticks) > 100
    assert max(gaps) < 0.5 * alone, (max(gaps), alone)
