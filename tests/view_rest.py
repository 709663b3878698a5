"""Waiting for a live view (tplib.display.image_view.ImageView) to come to rest: no job running or waiting,
and its last picture the exact one ("final"), for the tests that drive a view's messages."""
from __future__ import annotations

import time


def wait_until_at_rest(view, timeout: float = 10.0) -> None:
    """Return once ``view`` is at rest; raise AssertionError after ``timeout`` seconds."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with view._cond:
            busy = view._job is not None or view._unsettled is not None
        if not busy and view.timings and view.timings[-1][0] == "final":
            return
        time.sleep(0.02)
    raise AssertionError(f"the view did not come to rest; timings {list(view.timings)[-5:]}")
