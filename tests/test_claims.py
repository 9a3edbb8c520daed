"""Every claim the book makes about numbers, as a named test calling the same functions as the chapter."""
import math

import numpy as np
import pytest

from prr import crossing, experiments, frequency, metrics, params, regions, tuning
from prr.frequency import Loop
from prr.quasipoly import QuasiPolynomial

TS = params.SAMPLE_TIME


# --- frequency chapter ---
def test_plateau_factor_is_six_not_nine():
    """The PD plateau falls by ((kP + 300 kD)/(kP + 100 kD))^2 = 6.1 (joint 1), 6.3 (joint 2)."""
    f = [(frequency.plateau(Loop.pd(j, 300.0)) / frequency.plateau(Loop.pd(j, 100.0))) ** 2 for j in (0, 1)]
    assert f[0] == pytest.approx(6.12, abs=0.01) and f[1] == pytest.approx(6.32, abs=0.01)


def test_noise_gain_ratio_per_joint():
    r = [[frequency.noise_gain_ratio(Loop.pd(j, w), Loop.pr(j)) for w in (300.0, 100.0)] for j in (0, 1)]
    assert r[0] == pytest.approx([74.1, 12.1], abs=0.1)
    assert r[1] == pytest.approx([86.4, 13.7], abs=0.1)


def test_pr_comb_period_is_one_over_T():
    assert frequency.comb(Loop.pr(0))[2] == pytest.approx(38.4, abs=0.05)
    assert frequency.comb(Loop.pr(1))[2] == pytest.approx(35.1, abs=0.05)


def test_17_hz_maximum_is_a_resonance_and_300_has_none():
    p = frequency.closed_loop_poles(Loop.pd(0, 100.0))
    assert p[0] == pytest.approx(-32.7 + 78.5j, abs=0.05)
    assert frequency.peak_frequency(Loop.pd(0, 100.0)) == pytest.approx(16.3, abs=0.1)
    assert frequency.peak_frequency(Loop.pd(0, 100.0), sample_time=TS) == pytest.approx(15.9, abs=0.1)
    assert math.isnan(frequency.peak_frequency(Loop.pd(0, 300.0), sample_time=TS))
    assert frequency.knee_frequency(Loop.pd(0, 300.0)) == pytest.approx(24.4, abs=0.05)


@pytest.fixture(scope="module")
def bench_runs():
    return experiments.comparison()


def test_linear_theory_predicts_the_unsaturated_bench_spectra(bench_runs):
    """Median simulated / predicted torque PSD above 30 Hz within 15 % where the torque
    saturates less than 1 % of the time; below the prediction where it saturates."""
    r = params.ENCODER.resolution
    S_n = frequency.noise_psd(r, 0.25 * r)
    for label, run in bench_runs.items():
        f, p = metrics.spectrum(run.tau, TS)
        inner = f[1:-1]
        loops = (frequency.paper_loops(0)[label], frequency.paper_loops(1)[label])
        theory = frequency.torque_psd(inner, loops, frequency.mass_moments(run.q[:, 1]), S_n, sample_time=TS)
        sat = metrics.saturation_fraction(run.tau, params.ACTUATORS.tau_max)
        band = inner >= 30.0
        for j in (0, 1):
            ratio = float(np.median(p[1:-1, j][band] / theory[band, j]))
            if sat[j] < 0.01:
                assert 0.85 < ratio < 1.15, (label, j, ratio)
            else:
                assert ratio < 0.85, (label, j, ratio)


@pytest.mark.parametrize("joint", [0, 1])
def test_loop_gain_of_about_ten_reproduces_80_and_50_hz(joint):
    g = frequency.required_loop_gain(Loop.pd(joint, 100.0), 50.0, sample_time=TS)
    assert 10 < g < 13
    plant = frequency.plant_model(g)
    assert frequency.peak_frequency(Loop.pd(joint, 300.0), sample_time=TS, plant=plant) == pytest.approx(79, abs=2)
    g_pr = math.pi**2 / (Loop.pr(joint).T ** 2 * (Loop.pr(joint).kP + Loop.pr(joint).kR))
    assert g_pr == pytest.approx(4.65, abs=0.1) and g > g_pr
    pr = frequency.with_gain(Loop.pr(joint), g)
    assert crossing.unstable_count(pr.kP, pr.kR, pr.T) == 2


@pytest.mark.parametrize("joint", [0, 1])
def test_bench_effects_move_the_peaks_down(joint):
    loop = Loop.pd(joint, 100.0)
    base = frequency.peak_frequency(loop, sample_time=TS)
    for kwargs in ({"computation_delay": 1}, {"plant": frequency.plant_model(electrical=2e-3)},
                   {"plant": frequency.plant_model(0.89)}):
        assert frequency.peak_frequency(loop, sample_time=TS, **kwargs) < base
    res = frequency.peak_frequency(loop, sample_time=TS, plant=frequency.plant_model(resonance=80.0))
    assert res < 20                      # an 80 Hz mode does not move the omega_c = 100 peak to 50 Hz


def test_pi_axis_maps_resonance_to_50_and_knee_to_77():
    assert math.pi * frequency.peak_frequency(Loop.pd(0, 100.0), sample_time=TS) == pytest.approx(50, abs=1)
    assert math.pi * frequency.knee_frequency(Loop.pd(0, 300.0)) == pytest.approx(77, abs=1)


def test_delay_windows_switch_at_56_and_132_ms():
    g = tuning.paper_pr_gains()
    w = crossing.delay_windows(g.kP[0], g.kR[0], T_max=0.3)
    assert [round(1e3 * x, 1) for ab in w for x in ab] == [0.0, 56.1, 132.1, 168.4, 264.3, 280.7]


def test_undamped_optimum():
    g = tuning.paper_pr_gains()
    o = regions.optimum(g.kP[0], 0.0)
    assert o.sigma == pytest.approx(51.9, abs=0.05) and o.T == pytest.approx(0.0193, abs=1e-4)
    assert o.kR == pytest.approx(2 * g.kP[0] / math.e)
    achieved = -QuasiPolynomial.pr(g.kP[0], g.kR[0], g.T[0]).spectral_abscissa()
    assert achieved == pytest.approx(4.67, abs=0.01)


def test_delta_zero_design_stiffness_is_one_minus_two_over_e():
    g = tuning.pr_gains(50.0, 0.0, 196.0)
    assert g.kP - g.kR == pytest.approx((1 - 2 / math.e) * g.kP)
    assert g.sigma == pytest.approx(math.sqrt(g.kP))


def test_nyquist_counts_of_the_chapter():
    g = tuning.paper_pr_gains()
    assert crossing.nyquist_count(g.kP[0], g.kR[0], g.T[0]) == 0
    assert crossing.nyquist_count(g.kP[0], g.kR[0], 0.1) == 2


def test_ultimate_bound_of_the_bench():
    """w_bar from (2)-(6) about 64 rad/s^2; the bound about 194 mrad (undamped loop of
    joint 1) and 28 mrad (with the design damping, where ||h||_1 = 1 / (kP - kR))."""
    from prr import bounds, hardware
    from prr.trajectory import PaperTrajectory
    reference = PaperTrajectory().sampled(TS)
    speeds = np.array([reference.at(t)[2:4] for t in np.arange(0.0, 25.0, TS)])
    v_max = float(np.max(np.hypot(speeds[:, 0], speeds[:, 1])))
    w_bar = bounds.disturbance_bound(v_max, max(hardware.BENCH_FRICTION["viscous"]),
                                     float(np.hypot(*hardware.BENCH_FRICTION["coulomb"])))
    assert w_bar == pytest.approx(64.2, abs=0.1)
    g = tuning.paper_pr_gains()
    L0 = bounds.peak_to_peak_gain(g.kP[0], g.kR[0], g.T[0])
    Ld = bounds.peak_to_peak_gain(g.kP[0], g.kR[0], g.T[0], g.damping[0])
    assert 1e3 * L0 * w_bar == pytest.approx(194, abs=1) and 1e3 * Ld * w_bar == pytest.approx(28.4, abs=0.2)
    assert L0 / Ld == pytest.approx(6.8, abs=0.1)
