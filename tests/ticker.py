"""A thread that stands for the kernel's message and widget threads: it notes the time every
``interval`` seconds, so a test can count how often it ran while the GL thread worked."""
from __future__ import annotations

import contextlib
import threading
import time


@contextlib.contextmanager
def ticking(interval: float):
    """Run the ticker for the block; yields the list of its ticks (``time.perf_counter()``)."""
    ticks, stop = [], threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(interval)

    thread = threading.Thread(target=ticker)
    thread.start()
    try:
        yield ticks
    finally:
        stop.set()
        thread.join()
