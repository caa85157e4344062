"""marsupial.plan: arrays of the planned mission, the GIL released, stopping by signal or stop()."""

import json
import threading
import time
from pathlib import Path

import numpy as np

import marsupial
from conftest import seconds_to_interrupt


def test_a_solved_plan_has_one_row_per_waypoint(solved_plan: marsupial.Plan) -> None:
    n = len(solved_plan.times)
    assert n >= 2 and solved_plan.status == "solved"
    assert solved_plan.uav.shape == (n, 3) and solved_plan.ugv.shape == (n, 3)
    assert solved_plan.lengths.shape == solved_plan.ugv_yaw.shape == (n,)
    assert np.all(np.diff(solved_plan.times) >= 0.0) and solved_plan.times[0] == 0.0
    # The tether reaches from the outlet, above the UGV, to the UAV.
    reach = np.linalg.norm(solved_plan.uav - solved_plan.ugv, axis=1)
    assert np.all(solved_plan.lengths > 0.0) and np.all(solved_plan.lengths >= reach - 2.0)
    assert np.all(solved_plan.tension_uav > 0.0)


def test_the_same_seed_plans_the_same_path(
    scenario: marsupial.Scenario, world: marsupial.World, solved_plan: marsupial.Plan
) -> None:
    again = marsupial.plan(scenario, world, seed=scenario.seed)
    np.testing.assert_array_equal(again.uav, solved_plan.uav)
    np.testing.assert_array_equal(again.lengths, solved_plan.lengths)


def test_save_writes_plan_json_and_plan_yaml(solved_plan: marsupial.Plan, tmp_path: Path) -> None:
    written = solved_plan.save(tmp_path / "p")
    assert sorted(p.name for p in written) == ["plan.json", "plan.yaml"]
    assert json.loads((tmp_path / "p/plan.json").read_text())["status"] == "solved"


def test_a_python_thread_keeps_counting_while_plan_runs(
    scenario: marsupial.Scenario, world: marsupial.World
) -> None:
    timed = scenario.replace({"planner": {"stop_rule": "time_limit", "time_limit": 1.0}})
    count = [0]
    done = threading.Event()

    def counter() -> None:
        while not done.is_set():
            count[0] += 1

    thread = threading.Thread(target=counter)
    thread.start()
    time.sleep(0.05)
    before = count[0]
    start = time.monotonic()
    marsupial.plan(timed, world)
    planned_s = time.monotonic() - start
    during = count[0] - before
    done.set()
    thread.join()
    assert planned_s >= 1.0
    assert during > 100000


def test_sigint_during_plan_raises_keyboard_interrupt_within_1s(
    scenario: marsupial.Scenario, world: marsupial.World
) -> None:
    endless = scenario.replace({"planner": {"stop_rule": "time_limit", "time_limit": 60.0}})
    assert seconds_to_interrupt(lambda: marsupial.plan(endless, world), after_s=0.5) < 1.0


def test_stop_returning_true_ends_the_plan_as_interrupted(
    scenario: marsupial.Scenario, world: marsupial.World
) -> None:
    endless = scenario.replace({"planner": {"stop_rule": "time_limit", "time_limit": 60.0}})
    deadline = time.monotonic() + 0.3
    start = time.monotonic()
    plan = marsupial.plan(endless, world, stop=lambda: time.monotonic() > deadline)
    assert plan.status == "interrupted" and not plan.solved
    assert time.monotonic() - start < 1.5
