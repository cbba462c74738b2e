"""occam: depth impostors captured by pinhole and non-pinhole cameras, from Python.

Capture an impostor of a scene's object, intersect a scene's secondary rays with it, and score
the answers as an experiment does; or run a whole descriptor's sweep and load its table.
See docs/python.md.
"""

import os as _os

from . import _data_dir

# The kernels and plot scripts the library reads (core/util/runtime_files.h).
_os.environ.setdefault("OCCAM_DATA_DIR", _data_dir.DATA_DIR)

from ._occam import (  # noqa: E402
    END_REASONS,
    Answers,
    Error,
    Impostor,
    Rays,
    Scene,
    cameras,
    capture,
    describe,
    methods,
    metrics,
    vulkan_messages,
)
from ._occam import run as _run  # noqa: E402
from .progress import progress_bar  # noqa: E402
from .tables import load  # noqa: E402


def run(descriptor, results="results", set=None, force=False, progress=None):
    """Runs an experiment descriptor's sweep into ``results/<experiment>``, as ``occam run`` does.

    ``set`` overrides descriptor keys (``{"impostor.resolution": 128}``). ``progress(done,
    total)`` is called after each point; without one, a tqdm bar is shown when tqdm is
    installed. Ctrl-C stops the run after the point being computed, with the tables written for
    the points done (a rerun resumes), and raises KeyboardInterrupt. Returns the run's counts and
    its folder.
    """
    with progress_bar(progress) as report:
        return _run(_os.fspath(descriptor), _os.fspath(results), dict(set or {}), force, report)


__all__ = [
    "END_REASONS",
    "Answers",
    "Error",
    "Impostor",
    "Rays",
    "Scene",
    "cameras",
    "capture",
    "describe",
    "load",
    "methods",
    "metrics",
    "run",
    "vulkan_messages",
]
