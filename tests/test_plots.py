"""Figure functions return figures that show once, as PNG, without pyplot state."""
import matplotlib.pyplot as plt
import numpy as np

from prr import error_dynamics, plots, tuning
from prr.quasipoly import QuasiPolynomial


def test_figures_are_not_registered_with_pyplot_and_render_png():
    fig, ax = plots.figure()
    assert plt.get_fignums() == []
    assert fig._repr_png_().startswith(b"\x89PNG")


def test_decay_envelope_draws_the_response_and_three_weights():
    g = tuning.pr_gains(50, 0.7, 196)
    t, e = error_dynamics.response(g.kP, g.kR, g.T, damping=g.damping, t_end=0.1, samples=101)
    fig = plots.decay_envelope(t, e, g.sigma)
    left, right = fig.axes
    assert len(left.lines) == 2 and len(right.lines) == 3
    np.testing.assert_allclose(right.lines[1].get_ydata(), np.abs(e) * np.exp(g.sigma * t))


def test_loop_responses_draws_one_line_per_loop():
    t = np.linspace(0, 1, 11)
    fig = plots.loop_responses(t, {"a": np.cos(t), "b": np.sin(t)})
    assert [line.get_label() for line in fig.axes[0].lines] == ["a", "b"]


def test_root_certificates_draws_each_disk_to_scale():
    exact = QuasiPolynomial([[1, 3, 3, 1]], [0]).roots(-2, 0, 1)                    # (s + 1)^3
    split = QuasiPolynomial([[1 - 1e-6, 3, 3, 1]], [0]).roots(-2, 0, 1)
    fig = plots.root_certificates([("exact", exact), ("perturbed", split)], -1 + 0j, 0.03)
    axes = fig.axes
    assert len(axes) == 2
    circles = [p for p in axes[1].patches]
    assert len(circles) == 2 * len(split.values) == 6
    assert np.allclose(sorted(c.radius for c in circles[1::2]), sorted(split.radius))
    assert axes[0].get_xlim() == (-1.03, -0.97)
