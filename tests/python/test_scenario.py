"""marsupial.Scenario: files, dicts with the file's keys, errors with the CLI's message."""

import os
from pathlib import Path

import pytest

import marsupial

SOURCE_DIR = Path(__file__).resolve().parents[2]


def test_a_scenario_file_loads_and_round_trips_through_its_yaml(tmp_path: Path) -> None:
    scenario = marsupial.Scenario.load(SOURCE_DIR / "examples/scenarios/teatro_wall.yaml")
    scenario.validate()
    scenario.save(tmp_path / "again.yaml")
    assert marsupial.Scenario.load(tmp_path / "again.yaml") == scenario


def test_dict_keys_are_the_files_and_override_a_base() -> None:
    base = marsupial.Scenario.builtin("corridor")
    changed = base.replace({"planner": {"time_limit": 2.5}, "seed": 9})
    assert changed.seed == 9 and base.seed != 9
    assert "time_limit: 2.5" in changed.to_yaml()
    assert changed.map_path == "builtin:corridor"
    assert marsupial.Scenario.from_dict({}) == marsupial.Scenario()


def test_relative_map_paths_resolve_against_the_working_directory(tmp_path: Path) -> None:
    here = os.getcwd()
    os.chdir(tmp_path)
    try:
        scenario = marsupial.Scenario.from_dict({"map": {"path": "maps/a.bt"}})
    finally:
        os.chdir(here)
    assert scenario.map_path == str(tmp_path / "maps/a.bt")


def test_input_errors_are_value_errors_with_the_clis_line(tmp_path: Path) -> None:
    with pytest.raises(marsupial.InputError) as error:
        marsupial.Scenario.from_dict({"sim": {"step": -1}})
    assert isinstance(error.value, ValueError)
    assert str(error.value) == "<dict>: sim.step = -1: must be > 0"
    bad = tmp_path / "bad.yaml"
    bad.write_text("seed: 1\nsim:\n  step: -1\n")
    with pytest.raises(marsupial.InputError, match=rf"^{bad}:3: sim.step = -1: must be > 0$"):
        marsupial.Scenario.load(bad)
    with pytest.raises(marsupial.InputError, match=r"^name = moon: must be one of open_field\|corridor\|room$"):
        marsupial.Scenario.builtin("moon")
