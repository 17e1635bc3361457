"""A progress bar on a terminal for runs longer than a second; silence otherwise."""
from __future__ import annotations

import sys
from contextlib import contextmanager


@contextmanager
def progress_bar(total: int, enabled: bool = True, unit: str = "step", desc: str | None = None):
    """Yields ``update(done)`` (absolute count) or None when no bar is shown."""
    if not (enabled and sys.stderr.isatty()):
        yield None
        return
    from tqdm import tqdm

    # delay=1: the bar appears only once a run has taken a second
    with tqdm(total=total, unit=unit, desc=desc, delay=1.0, leave=False, dynamic_ncols=True) as bar:
        def update(done: int) -> None:
            bar.update(done - bar.n)
        yield update
