"""marsupial.catenary.solve against closed forms, over arrays."""

import numpy as np
import pytest
from numpy.typing import NDArray

import marsupial
from marsupial import catenary
from conftest import python_calls


def symmetric_parameter(
    half_span: NDArray[np.float64], length: NDArray[np.float64]
) -> NDArray[np.float64]:
    """a with 2 a sinh(h / a) = L for ends at one height, by bisection over arrays."""
    lo = np.full_like(half_span, 1e-6)
    hi = np.full_like(half_span, 1e6)
    for _ in range(200):
        mid = np.sqrt(lo * hi)
        too_long = 2.0 * mid * np.sinh(half_span / mid) > length
        lo = np.where(too_long, mid, lo)
        hi = np.where(too_long, hi, mid)
    a: NDArray[np.float64] = np.sqrt(lo * hi)
    return a


def test_symmetric_spans_match_the_closed_form_sag_and_tensions() -> None:
    rng = np.random.default_rng(7)
    n = 500
    span = rng.uniform(1.0, 20.0, n)
    length = span * rng.uniform(1.01, 1.5, n)
    start = rng.uniform(-5.0, 5.0, (n, 3))
    end = start + np.stack([span, np.zeros(n), np.zeros(n)], axis=1)
    solution = catenary.solve(start, end, length, weight=2.0)
    a = symmetric_parameter(span / 2.0, length)
    assert np.all(solution.status == "slack")
    np.testing.assert_allclose(solution.a, a, rtol=1e-6)
    np.testing.assert_allclose(solution.sag, a * (np.cosh(span / 2.0 / a) - 1.0), rtol=1e-6)
    np.testing.assert_allclose(solution.tension_uav, 2.0 * a * np.cosh(span / 2.0 / a), rtol=1e-6)
    np.testing.assert_allclose(solution.lowest_point[:, 0], start[:, 0] + span / 2.0, atol=1e-6)


def test_regimes_come_back_by_name_and_scalars_broadcast() -> None:
    solution = catenary.solve(
        np.zeros(3),
        [[3.0, 0.0, 4.0], [3.0, 0.0, 4.0], [0.0, 0.0, 4.0], [8.0, 0.0, 0.5]],
        [5.0, 6.0, 6.0, 12.0],
        ground=[np.nan, np.nan, np.nan, 0.0],
    )
    assert list(solution.status) == ["taut", "slack", "vertical", "touches_ground"]
    assert np.isinf(solution.a[0]) and np.isinf(solution.tension_uav[0])
    assert solution.lying_length[3] > 0.0 and solution.lying_length[1] == 0.0
    assert solution.points is None


def test_sampled_points_run_from_outlet_to_uav() -> None:
    start = np.array([[0.0, 0.0, 1.0], [1.0, 2.0, 0.5]])
    end = np.array([[4.0, 0.0, 3.0], [1.0, 6.0, 2.5]])
    solution = catenary.solve(start, end, 6.0, samples=25)
    assert solution.points is not None and solution.points.shape == (2, 25, 3)
    np.testing.assert_allclose(solution.points[:, 0], start, atol=1e-9)
    np.testing.assert_allclose(solution.points[:, -1], end, atol=1e-9)
    arc = np.linalg.norm(np.diff(solution.points, axis=1), axis=2).sum(axis=1)
    np.testing.assert_allclose(arc, 6.0, rtol=2e-3)


def test_bad_rows_raise_input_error_naming_the_row() -> None:
    with pytest.raises(marsupial.InputError, match=r"^length\[1\] = -1: must be finite and > 0$"):
        catenary.solve(np.zeros((2, 3)), np.ones((2, 3)), [2.0, -1.0])
    with pytest.raises(ValueError, match=r"^p_to = shape \(2, 2\): must be \(N, 3\) or \(3,\)$"):
        catenary.solve(np.zeros(3), np.ones((2, 2)), 2.0)
    with pytest.raises(marsupial.InputError, match="must match p_from"):
        catenary.solve(np.zeros((3, 3)), np.ones((2, 3)), 2.0)


def test_arrays_cross_without_a_python_loop_per_problem() -> None:
    n = 20000
    start = np.zeros((n, 3))
    end = np.tile([3.0, 1.0, 2.0], (n, 1))
    lengths = np.linspace(4.0, 8.0, n)
    calls = python_calls(lambda: catenary.solve(start, end, lengths, samples=3))
    assert calls < 20
