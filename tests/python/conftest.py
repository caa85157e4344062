"""Shared fixtures: the built-in open field, a quick scenario on it and one plan."""

import os
import signal
import sys
import threading
import time
from typing import Callable, Dict

import pytest

import marsupial


@pytest.fixture(scope="session")
def scenario() -> marsupial.Scenario:
    """open_field with a short, deterministic search and no time-consuming stop rule."""
    return marsupial.Scenario.builtin("open_field").replace(
        {"planner": {"stop_rule": "iterations", "iterations": 700, "time_limit": 20.0}, "seed": 1}
    )


@pytest.fixture(scope="session")
def world(scenario: marsupial.Scenario) -> marsupial.World:
    return marsupial.World.load(scenario)


@pytest.fixture(scope="session")
def solved_plan(scenario: marsupial.Scenario, world: marsupial.World) -> marsupial.Plan:
    plan = marsupial.plan(scenario, world)
    assert plan.solved, plan.reason
    return plan


def interrupt_after(seconds: float) -> threading.Timer:
    """Sends this process SIGINT from another thread after `seconds`."""
    timer = threading.Timer(seconds, os.kill, args=(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def seconds_to_interrupt(call: Callable[[], object], after_s: float) -> float:
    """How long `call` went on after SIGINT arrived; fails unless it raised KeyboardInterrupt."""
    timer = interrupt_after(after_s)
    start = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
    finally:
        timer.cancel()
    return time.monotonic() - start - after_s


def python_calls(call: Callable[[], object]) -> int:
    """Python-level calls and C calls seen by the profiler while `call` runs."""
    counts: Dict[str, int] = {"calls": 0}

    def profile(frame: object, event: str, arg: object) -> None:
        if event in ("call", "c_call"):
            counts["calls"] += 1

    sys.setprofile(profile)
    try:
        call()
    finally:
        sys.setprofile(None)
    return counts["calls"]
