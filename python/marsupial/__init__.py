"""marsupial from Python: plan, simulate and evaluate tethered UAV-UGV robots.

SI units throughout (metres, seconds, newtons, radians); arrays are numpy arrays, points (N, 3)
in the world frame, z up. See docs/python.md.
"""

from __future__ import annotations

import json
import os
import tempfile
from typing import Any, Callable, Dict, Optional, Union

from marsupial import catenary
from marsupial._core import (
    InputError,
    Plan,
    Run,
    Scenario,
    World,
    plan,
    simulate,
)
from marsupial import _core

__all__ = [
    "InputError",
    "Plan",
    "Run",
    "Scenario",
    "World",
    "catenary",
    "evaluate",
    "plan",
    "run",
    "simulate",
]

PathLike = Union[str, "os.PathLike[str]"]


def evaluate(run_or_dir: Union[Run, PathLike]) -> Dict[str, Any]:
    """Evaluates a run folder (or a Run, saved first into a new temporary folder when it was
    not saved) and returns its metrics.json as a dict; metrics.json and report.html are
    written into the folder. Raises InputError for a missing or malformed file."""
    if isinstance(run_or_dir, Run):
        folder = run_or_dir.dir
        if folder is None:
            folder = run_or_dir.save(tempfile.mkdtemp(prefix="marsupial-run-"))
    else:
        folder = os.fspath(run_or_dir)
    result: Dict[str, Any] = json.loads(_core.evaluate_dir(folder))
    return result


def run(
    scenario: Scenario,
    out_dir: PathLike,
    world: Optional[World] = None,
    stop: Optional[Callable[[], bool]] = None,
) -> Dict[str, Any]:
    """Plans, simulates and evaluates `scenario` into the run folder `out_dir`, as
    `marsupial run` does, and returns its metrics.json as a dict (naming the failed stage when
    one failed). Releases the GIL; Ctrl-C raises KeyboardInterrupt."""
    result: Dict[str, Any] = json.loads(_core.run_to_dir(scenario, os.fspath(out_dir), world, stop))
    return result
