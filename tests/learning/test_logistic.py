"""The fit on synthetic ground truth: features drawn from known weights, labels
from the sigmoid; the fit recovers the weights within its standard errors."""

import numpy as np
import pytest

from pedrisk_sumo.learning.logistic import auc, brier, fit_logistic, log_loss, reliability, sigmoid

TRUE_W = np.array([-2.0, 1.5, 0.8, -1.2, -0.7, 0.4])


def synthetic(n, seed):
    rng = np.random.default_rng(seed)
    # the estimator's feature layout: a bias column, densities and distances in [0, 1]
    z = np.column_stack([np.ones(n), rng.random((n, 5))])
    y = (rng.random(n) < sigmoid(z @ TRUE_W)).astype(float)
    return z, y


def test_the_fit_recovers_known_weights_within_its_standard_errors():
    z, y = synthetic(200_000, seed=1)
    fit = fit_logistic(z, y, l2=1e-6)
    assert fit.converged
    err = np.abs(fit.weights - TRUE_W) / fit.std_errors
    assert np.all(err < 4.0), err  # 4 sigma, six weights: fails by chance with p < 4e-4
    assert np.all(fit.std_errors < 0.1)


def test_standard_errors_are_honest_over_repeated_samples():
    # over 40 independent samples the weights scatter as the fit says they do
    fits = [fit_logistic(*synthetic(5000, seed=s), l2=1e-6) for s in range(40)]
    w = np.array([f.weights for f in fits])
    se = np.mean([f.std_errors for f in fits], axis=0)
    ratio = w.std(axis=0) / se
    assert np.all((ratio > 0.6) & (ratio < 1.5)), ratio


def test_the_penalty_shrinks_all_but_the_bias():
    z, y = synthetic(2000, seed=3)
    loose, tight = fit_logistic(z, y, l2=1e-6), fit_logistic(z, y, l2=1e4)
    assert np.all(np.abs(tight.weights[1:]) < 0.05)
    assert np.abs(tight.weights[0]) > 0.5  # the bias still fits the base rate
    assert np.mean(sigmoid(z @ tight.weights)) == pytest.approx(y.mean(), abs=0.01)
    assert not np.allclose(loose.weights, tight.weights)


def test_separable_data_converge_under_the_penalty():
    z = np.column_stack([np.ones(100), np.r_[np.zeros(50), np.ones(50)]])
    y = np.r_[np.zeros(50), np.ones(50)]
    fit = fit_logistic(z, y, l2=1.0)
    assert fit.converged and np.all(np.isfinite(fit.weights))


def test_scores():
    y = np.array([0, 0, 1, 1], dtype=float)
    p = np.array([0.1, 0.2, 0.8, 0.9])
    assert brier(p, y) == pytest.approx((0.01 + 0.04 + 0.04 + 0.01) / 4)
    assert log_loss(p, y) == pytest.approx(-np.mean(np.log([0.9, 0.8, 0.8, 0.9])))
    rel = reliability(p, y, bins=10)
    assert list(rel.count) == [0, 1, 1, 0, 0, 0, 0, 0, 1, 1]
    assert rel.ece == pytest.approx(np.mean([0.1, 0.2, 0.2, 0.1]))
    perfect = reliability(np.full(1000, 0.3), (np.arange(1000) < 300).astype(float))
    assert perfect.ece == pytest.approx(0.0, abs=1e-12)
    assert auc(p, y) == 1.0 and auc(1.0 - p, y) == 0.0
    assert auc(np.array([0.1, 0.5, 0.5, 0.9]), y) == pytest.approx(0.875)  # one tie of four pairs
    assert np.isnan(auc(p, np.ones(4)))


def test_bad_input():
    with pytest.raises(ValueError, match="labels"):
        fit_logistic(np.ones((3, 1)), np.array([0.0, 2.0, 1.0]))
    with pytest.raises(ValueError, match="shape|must be"):
        fit_logistic(np.ones(3), np.zeros(3))
