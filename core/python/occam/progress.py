"""The progress report of occam.run: the caller's callback, or a tqdm bar where tqdm is installed."""

import contextlib


@contextlib.contextmanager
def progress_bar(callback):
    """Yields what occam's run calls after each point: `callback`, a tqdm bar, or None."""
    if callback is not None:
        yield callback
        return
    try:
        from tqdm import tqdm
    except ImportError:
        yield None
        return
    bar = None

    def report(done, total):
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, unit="point")
        bar.update(done - bar.n)

    try:
        yield report
    finally:
        if bar is not None:
            bar.close()
