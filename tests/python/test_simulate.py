"""marsupial.simulate, evaluate and run: recorded series as arrays, run folders, signals."""

import json
from pathlib import Path

import numpy as np
import pytest

import marsupial
from conftest import python_calls, seconds_to_interrupt


@pytest.fixture(scope="module")
def short_run(solved_plan: marsupial.Plan) -> marsupial.Run:
    """The plan's first seconds: the run stops as timed out."""
    return marsupial.simulate(solved_plan, max_sim_time=4.0)


def test_the_series_come_back_as_arrays_with_one_row_per_record(short_run: marsupial.Run) -> None:
    assert short_run.status == "timed_out"
    uav, ugv, tether = short_run.uav, short_run.ugv, short_run.tether
    assert uav["t"][-1] <= 4.0 + 1e-9 and len(uav["t"]) == len(ugv["t"]) >= 70
    assert uav["p"].shape == (len(uav["t"]), 3) and uav["q"].shape == (len(uav["t"]), 4)
    assert uav["airborne"].dtype == np.bool_
    assert short_run.summary["sim_time_s"] == pytest.approx(4.0, abs=0.01)
    frames, joints, _ = tether["joints"].shape
    assert frames == len(tether["t"]) and tether["on_drum"].shape == (frames, joints)
    assert np.all(np.isnan(tether["joints"][tether["on_drum"]]))
    assert np.all(np.isfinite(tether["joints"][~tether["on_drum"]]))
    # Rigid elements: consecutive hanging joints lie their rest length apart in every frame,
    # within the exact backend's projection tolerance (1e-6 m).
    hanging = ~tether["on_drum"][:, :-1] & ~tether["on_drum"][:, 1:]
    gaps = np.linalg.norm(np.diff(tether["joints"], axis=1), axis=2)
    assert np.abs(gaps - tether["rest_length"][:, :-1])[hanging].max() < 2e-6
    assert list(short_run.events["event"][:1]) == ["start"]
    assert python_calls(lambda: short_run.tether) < 10


def test_a_saved_run_evaluates_to_its_metrics(short_run: marsupial.Run, tmp_path: Path) -> None:
    folder = short_run.save(tmp_path / "run")
    assert short_run.dir == folder
    for name in ("config.yaml", "mission.yaml", "uav.csv", "tether.csv", "summary.json"):
        assert (folder / name).is_file()
    metrics = marsupial.evaluate(short_run)
    assert metrics == json.loads((folder / "metrics.json").read_text())
    assert (folder / "report.html").is_file()


def test_sim_overrides_set_the_sim_block(solved_plan: marsupial.Plan) -> None:
    run = marsupial.simulate(solved_plan, max_sim_time=0.5, backend="ode", step=0.002)
    assert run.summary["backend"] == "ode" and run.summary["step_s"] == 0.002
    with pytest.raises(marsupial.InputError, match=r"^<dict>: sim.step = -1: must be > 0$"):
        marsupial.simulate(solved_plan, step=-1)


def test_sigint_during_simulate_raises_keyboard_interrupt_within_1s(
    solved_plan: marsupial.Plan,
) -> None:
    def paced() -> None:
        marsupial.simulate(solved_plan, realtime=True)

    assert seconds_to_interrupt(paced, after_s=0.5) < 1.0


def test_run_writes_a_run_folder_and_returns_its_metrics(
    scenario: marsupial.Scenario, world: marsupial.World, tmp_path: Path
) -> None:
    quick = scenario.replace({"sim": {"max_sim_time": 2.0}})
    metrics = marsupial.run(quick, tmp_path / "run", world)
    assert metrics == json.loads((tmp_path / "run/metrics.json").read_text())
    assert (tmp_path / "run/plan.json").is_file() and (tmp_path / "run/report.html").is_file()


def test_a_mission_file_flies_in_the_given_scenario(
    solved_plan: marsupial.Plan, tmp_path: Path
) -> None:
    solved_plan.save(tmp_path)
    run = marsupial.simulate(tmp_path / "plan.yaml", solved_plan.scenario, max_sim_time=1.0)
    assert run.status == "timed_out" and run.summary["targets_total"] == len(solved_plan.times)
    np.testing.assert_allclose(run.ugv["p"][0, :2], solved_plan.ugv[0, :2], atol=0.05)
    with pytest.raises(marsupial.InputError, match="missing.yaml"):
        marsupial.simulate(tmp_path / "missing.yaml")
