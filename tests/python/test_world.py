"""marsupial.World: the pipeline's world and its field and exact queries on arrays."""

import numpy as np
import pytest

import marsupial
from conftest import python_calls


def test_builtin_worlds_load_by_name_and_by_map_path() -> None:
    corridor = marsupial.World.load("corridor").info()
    assert marsupial.World.load("builtin:corridor").info()["field_nodes"] == corridor["field_nodes"]
    assert corridor["field_nodes"] > 0 and corridor["exact_voxels"] > 0
    with pytest.raises(marsupial.InputError, match="does_not_exist.bt"):
        marsupial.World.load("does_not_exist.bt")


def test_workspace_replaces_the_scenarios(world: marsupial.World) -> None:
    small = marsupial.World.load("open_field", workspace=[[-2.0, -2.0, 0.0], [2.0, 2.0, 3.0]])
    np.testing.assert_allclose(small.info()["workspace"], [[-2, -2, 0], [2, 2, 3]])
    assert small.info()["field_nodes"] < world.info()["field_nodes"]


def test_field_distances_agree_with_exact_clearance_within_a_voxel(world: marsupial.World) -> None:
    low, high = np.asarray(world.info()["workspace"])
    points = np.random.default_rng(3).uniform(low, high, (2000, 3))
    field = world.distance(points)
    exact = world.exact_clearance(points, max_distance=50.0)
    resolution = world.info()["field_resolution"]
    assert field.shape == (2000,) and exact.shape == (2000,)
    assert np.max(np.abs(field - exact)) < 2.0 * resolution


def test_gradients_match_finite_differences_of_the_field(world: marsupial.World) -> None:
    low, high = np.asarray(world.info()["workspace"])
    points = np.random.default_rng(4).uniform(low + 1.0, high - 1.0, (500, 3))
    distance, gradient = world.distance_and_gradient(points)
    np.testing.assert_array_equal(distance, world.distance(points))
    h = 1e-6
    for axis in range(3):
        step = np.zeros(3)
        step[axis] = h
        numeric = (world.distance(points + step) - world.distance(points - step)) / (2.0 * h)
        # Points on a cell face have one-sided slopes; nearly all are inside a cell.
        assert np.mean(np.abs(numeric - gradient[:, axis]) < 1e-4) > 0.98


def test_queries_take_arrays_without_a_python_loop_per_point(world: marsupial.World) -> None:
    points = np.zeros((50000, 3))
    assert python_calls(lambda: world.distance_and_gradient(points)) < 10
    with pytest.raises(marsupial.InputError, match=r"^points = shape \(4,\): must be"):
        world.distance(np.zeros(4))
