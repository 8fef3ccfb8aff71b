"""LQR gains: the optimality conditions, a closed form, closed-loop stability, the jerk limit."""

import math

import numpy as np
import pytest

from pedrisk_sumo.core.lqr import (
    PAPER_K_CRUISE,
    PAPER_K_YIELD,
    LqrParams,
    cruise_model,
    cruise_step,
    dlqr_gain,
    gains,
    yield_model,
    yield_step,
)

DT = 0.1


def closed_loop_cost(a, b, q, r, k):
    """P of the cost x'Px of the closed loop u = -Kx: the discrete Lyapunov
    equation P = Q + K'RK + (A - BK)' P (A - BK), solved as one linear system
    (numpy only: no Riccati solver)."""
    phi = a - b @ k
    n = a.shape[0]
    lhs = np.eye(n * n) - np.kron(phi.T, phi.T)
    rhs = (q + k.T @ r @ k).reshape(-1)
    return np.linalg.solve(lhs, rhs).reshape(n, n)


def models(p, dt):
    yield "cruise", *cruise_model(dt, p.j2_mps3), np.diag(p.q_cruise), np.array([[p.r_cruise]])
    yield "yield", *yield_model(dt, p.j1_mps3), np.diag(p.q_yield), np.array([[p.r_yield]])


@pytest.mark.parametrize("dt", [0.05, 0.1, 0.2])
def test_each_gain_is_the_fixed_point_of_its_own_closed_loop_cost(dt):
    """The LQR gain K satisfies K = (R + B'PB)^-1 B'PA with P the cost of the
    loop it closes; any other stabilising gain would not."""
    p = LqrParams()
    for name, a, b, q, r, k in (
        (*model, np.array([gain])) for model, gain in zip(models(p, dt), gains(p, dt), strict=True)
    ):
        cost = closed_loop_cost(a, b, q, r, k)
        implied = np.linalg.solve(r + b.T @ cost @ b, b.T @ cost @ a)
        assert implied == pytest.approx(k, rel=1e-8, abs=1e-12), name


def test_each_gain_is_optimal_against_nearby_gains():
    """A perturbed gain costs more from every start (P grows, in trace)."""
    p = LqrParams()
    rng = np.random.default_rng(7)
    for (_, a, b, q, r), gain in zip(models(p, DT), gains(p, DT), strict=True):
        k = np.array([gain])
        best = np.trace(closed_loop_cost(a, b, q, r, k))
        for _ in range(20):
            other = k * (1.0 + 0.05 * rng.standard_normal(k.shape))
            if np.abs(np.linalg.eigvals(a - b @ other)).max() >= 1.0:
                continue  # an unstable loop: an infinite cost
            assert np.trace(closed_loop_cost(a, b, q, r, other)) > best


@pytest.mark.parametrize(("a", "b", "q", "r"), [(1.0, 0.1, 1.0, 1.0), (0.9, 2.0, 5.0, 0.3),
                                                (1.2, 0.5, 0.01, 10.0)])  # fmt: skip
def test_a_scalar_system_has_the_closed_form_gain(a, b, q, r):
    """x' = a x + b u, cost q x^2 + r u^2: the Riccati equation is the quadratic
    b^2 p^2 + (r (1 - a^2) - q b^2) p - q r = 0, and k = a b p / (r + b^2 p)."""
    c = r * (1.0 - a * a) - q * b * b
    p_dare = (-c + math.sqrt(c * c + 4.0 * b * b * q * r)) / (2.0 * b * b)
    k = dlqr_gain(np.array([[a]]), np.array([[b]]), np.array([[q]]), np.array([[r]]))
    assert k[0, 0] == pytest.approx(a * b * p_dare / (r + b * b * p_dare), rel=1e-10)


def test_the_paper_preset_is_the_printed_gains():
    assert gains(LqrParams(gains="paper"), DT) == (PAPER_K_CRUISE, PAPER_K_YIELD)


@pytest.mark.parametrize("preset", ["computed", "paper"])
def test_closed_loops_are_stable(preset):
    k_crs, k_yld = gains(LqrParams(gains=preset), DT)
    a, b = cruise_model(DT, 0.9)
    assert np.abs(np.linalg.eigvals(a - b @ np.array([k_crs]))).max() < 1.0
    a3, b3 = yield_model(DT, 2.0)
    assert np.abs(np.linalg.eigvals(a3 - b3 @ np.array([k_yld]))).max() < 1.0


def test_step_response_respects_jerk_and_acceleration_limits_and_converges():
    p = LqrParams()
    k_crs, k_yld = gains(p, DT)
    v, a = 0.0, 0.0
    accels = []
    for _ in range(600):
        a_new = cruise_step(k_crs, v, a, 8.33, p, DT, -2.0, 2.0)
        assert abs(a_new - a) <= 0.9 * DT + 1e-12  # j2
        assert -2.0 <= a_new <= 2.0
        v += a_new * DT
        a = a_new
        accels.append(a)
    assert v == pytest.approx(8.33, abs=0.01) and max(accels) == pytest.approx(2.0)
    d, v, a = 30.0, 8.33, 0.0
    for _ in range(600):
        a_new = yield_step(k_yld, d, v, a, p, DT, -3.5, 2.0)
        assert abs(a_new - a) <= 2.0 * DT + 1e-12  # j1
        d -= v * DT
        v = max(v + a_new * DT, 0.0)
        a = a_new
    assert v == pytest.approx(0.0, abs=0.05) and d == pytest.approx(0.0, abs=0.5)


def test_paper_gains_differ_from_dlqr_for_every_step_length():
    for dt in np.linspace(0.01, 1.0, 100):
        k_crs, k_yld = gains(LqrParams(), float(dt))
        assert not np.allclose(k_crs, PAPER_K_CRUISE, atol=5e-4) or not np.allclose(
            k_yld, PAPER_K_YIELD, atol=5e-4
        )


def test_unknown_preset():
    with pytest.raises(ValueError, match="gains must be one of"):
        LqrParams(gains="matlab")


@pytest.mark.parametrize("dt", [0.02, 0.05, 0.1, 0.2, 0.5])
@pytest.mark.parametrize("q, r", [((5.0, 100.0, 0.1), 1500.0), ((1.0, 10.0, 1.0), 10.0)])
def test_the_yield_gain_is_python_controls_bit_for_bit(dt, q, r):
    """A pin, not a check of the method: the committed results (docs/results)
    were made with python-control's dlqr gains, so these stay those, bit for bit."""
    control = pytest.importorskip("control")
    p = LqrParams(q_yield=q, r_yield=r)
    a, b = yield_model(dt, p.j1_mps3)
    k, _, _ = control.dlqr(a, b, np.diag(q), np.array([[r]]))
    assert gains(p, dt)[1] == tuple(np.ravel(k).tolist())
    a, b = cruise_model(dt, p.j2_mps3)
    k, _, _ = control.dlqr(a, b, np.diag(p.q_cruise), np.array([[p.r_cruise]]))
    assert gains(p, dt)[0] == tuple(np.ravel(k).tolist())
