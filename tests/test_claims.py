"""Every claim the book makes about numbers, as a named test calling the same functions as the chapter."""
import math

import numpy as np
import pytest

from conftest import ROOT
from prr import arm_checks, decay, error_dynamics, experiments, metrics, pages, params, tuning
from prr.arm import TwoLinkArm
from prr.control import PRG
from prr.simulate import simulate
from prr.trajectory import PAPER_PATH, PaperTrajectory, printed_circle_jump


# --- arm, tracking, PR controller and tuning chapters ---
# Each fixture makes the runs of one chapter cell, with the chapter's arguments.

@pytest.fixture(scope="module")
def arm_model():
    return TwoLinkArm()


@pytest.fixture(scope="module")
def arm_samples(arm_model):
    return arm_checks.draw_samples(arm_model, np.random.default_rng(0))


@pytest.fixture(scope="module")
def arm_swings(arm_model):
    q0, dq0 = (2.0, -1.0), (0.0, 3.0)
    _, q, dq = arm_checks.free_swing(arm_model, q0, dq0, t_end=10.0)
    free = experiments.free_swing(q0, dq0, t_end=10.0)
    return {"DOP853": arm_checks.energy_drift(arm_model, q, dq),
            "RK4": arm_checks.energy_drift(arm_model, free.q, free.dq), "q": q}


@pytest.fixture(scope="module")
def arm_references():
    reference, line = PaperTrajectory(), PaperTrajectory(transfer="line")
    t = np.linspace(0, 25, 10001)
    after = np.array([1e-1, 1e-2, 1e-3, 1e-4])
    return {"reference": reference, "joint": reference.joint(t), "after": after,
            "ddq_line": line.departure_acceleration(after),
            "ddq_joint": reference.departure_acceleration(after)}


@pytest.fixture(scope="module")
def ideal_runs():
    return experiments.ideal_runs()


@pytest.fixture(scope="module")
def ideal_merit(ideal_runs):
    return {name: metrics.tracking_figures(run) for name, run in ideal_runs.items()}


@pytest.fixture(scope="module")
def ideal_mismatch():
    return experiments.model_mismatch((0.8, 1.0, 1.2))


@pytest.fixture(scope="module")
def ideal_sampling():
    ideal, sampled = experiments.sampling_study((1e-3, 0.5e-3, 0.25e-3))
    return ideal, {step: metrics.joint_gap(run, ideal) for step, run in sampled.items()}


@pytest.fixture(scope="module")
def pr_joint1():
    gains = tuning.paper_pr_gains()
    kP, kR, T, c, sigma = (getattr(gains, k)[0] for k in ("kP", "kR", "T", "damping", "sigma"))
    return kP, kR, T, c, sigma


# The arm chapter: the model.

def test_I2_read_in_g_m2_would_make_link_2_hundreds_of_times_lighter_than_a_rod():
    p = params.TABLE1
    assert arm_checks.thin_rod_ratio(p, p.I2 * 1e-3) > 100
    assert 0.1 < arm_checks.thin_rod_ratio(p, p.I2) < 10     # read in kg m^2: plausible


def test_inertia_matrix_is_positive_definite_over_the_grid(arm_model):
    assert arm_checks.inertia_eigenvalues(arm_model, 61).min() > 1e-3


def test_christoffel_coriolis_makes_dM_minus_2C_skew_symmetric(arm_model, arm_samples):
    states = arm_samples[0]
    assert arm_checks.skew_defect(arm_model, states[:, :2], states[:, 2:]) < 1e-15


def test_printed_coriolis_matrix_is_not_skew_symmetric(arm_model, arm_samples):
    states = arm_samples[0]
    assert arm_checks.skew_defect(arm_model, states[:, :2], states[:, 2:], printed=True) > 1e-2


def test_printed_coriolis_matrix_gives_the_same_dynamics(arm_model, arm_samples):
    states = arm_samples[0]
    assert arm_checks.coriolis_gap(arm_model, states[:, :2], states[:, 2:]) < 1e-15


@pytest.mark.parametrize("integrator", ["DOP853", "RK4"])
def test_free_swing_keeps_its_energy_to_below_1e_6(arm_swings, integrator):
    assert np.abs(arm_swings[integrator]).max() < 1e-6


def test_free_swing_is_a_large_motion(arm_swings):
    assert np.ptp(arm_swings["q"][:, 1]) > 1.0      # rad: the check is not of an arm at rest


def test_inverse_then_forward_kinematics_is_a_round_trip(arm_model, arm_samples):
    assert arm_checks.fk_ik_error(arm_model, arm_samples[1]) < 1e-14


def test_forward_then_inverse_kinematics_is_a_round_trip(arm_model, arm_samples):
    assert arm_checks.ik_fk_error(arm_model, arm_samples[2]) < 1e-11


def test_sympy_lagrangian_gives_the_hand_coded_model(arm_model, arm_samples):
    assert arm_checks.lagrangian_gap(arm_model, arm_samples[0][:200]) < 1e-14


# The arm chapter: the reference.

def test_printed_circle_would_jump_by_radius_times_sqrt_2(arm_references):
    path = arm_references["reference"].path
    assert printed_circle_jump(path) == pytest.approx(path.radius * math.sqrt(2))


def test_continuous_circle_starts_and_ends_where_the_arm_waits(arm_references):
    reference = arm_references["reference"]
    p = reference.cartesian(np.array(reference.path.times[2:4]))[0]
    assert np.allclose(p, reference.path.via, atol=1e-12)


def test_straight_line_acceleration_grows_like_the_inverse_square_root(arm_references):
    after, ddq = arm_references["after"], arm_references["ddq_line"]
    slope = np.polyfit(np.log(after[1:]), np.log(ddq[1:]), 1)[0]
    assert slope == pytest.approx(-0.5, abs=0.02)


def test_joint_space_move_starts_from_zero_acceleration(arm_references):
    after, ddq = arm_references["after"], arm_references["ddq_joint"]
    assert np.polyfit(np.log(after[1:]), np.log(ddq[1:]), 1)[0] == pytest.approx(1.0, abs=0.02)
    assert ddq[-1] < 1e-2


def test_joint_references_stay_bounded(arm_references):
    _, dq, ddq = arm_references["joint"]
    assert np.abs(dq).max() < 2.0 and np.abs(ddq).max() < 5.0
    assert np.abs(ddq).max() < arm_references["ddq_line"][-1] / 100


# The tracking chapter.

def test_rounding_the_delays_to_whole_samples_changes_the_errors_little(ideal_runs):
    pr = ideal_runs["PR+G"]
    pr_round = simulate(PRG(delay_mode="round"))
    assert np.abs(pr_round.e - pr.e).max() < 1e-3 * pr.peak_error().max()


def test_pd_and_pr_track_equally_well_in_the_ideal_setting(ideal_merit):
    pd, pr = ideal_merit["PD+G"]["peak_error"], ideal_merit["PR+G"]["peak_error"]
    assert np.abs(pd - pr).max() < 0.1 * max(pd.max(), pr.max())


@pytest.mark.parametrize("name", ["PD+G", "PR+G"])
def test_errors_peak_during_the_first_move_and_vanish_at_rest(ideal_runs, name):
    run = ideal_runs[name]
    t1, t2 = PAPER_PATH.times[:2]
    at = run.t[np.abs(run.e).argmax(axis=0)]
    assert np.all((t1 < at) & (at < t2))
    assert run.peak_error(t_min=24.5).max() < 1e-4 * run.peak_error().max()


@pytest.mark.parametrize("name", ["PD+G", "PR+G"])
def test_peak_torques_stay_within_the_motor_limits(ideal_merit, name):
    assert np.all(ideal_merit[name]["peak_torque"] < params.ACTUATORS.tau_max)


@pytest.mark.parametrize("name", ["PD+G", "PR+G"])
def test_torques_are_mostly_gravity_compensation(ideal_runs, name):
    run = ideal_runs[name]
    rest = np.abs(run.tau - run.settings["plant"].G(run.q)).max(axis=0)
    assert np.all(rest < 0.2 * np.abs(run.tau).max(axis=0))


@pytest.mark.parametrize("name", ["PD+G", "PR+G"])
def test_end_effector_stays_within_half_a_millimetre_of_its_path(ideal_merit, name):
    assert ideal_merit[name]["peak_path_error"] < 5e-4


def test_a_20_percent_model_error_raises_every_peak_error(ideal_mismatch, ideal_runs):
    exact_worst = max(r.peak_error().max() for r in ideal_runs.values())
    wrong = [run for (_, f), run in ideal_mismatch.items() if f != 1.0]
    assert min(run.peak_error().max() for run in wrong) > 2 * exact_worst


@pytest.mark.parametrize("name", ["PD+G", "PR+G"])
def test_a_model_error_leaves_an_offset_at_rest(ideal_mismatch, name):
    offset = {f: metrics.window_peak(run, 3.5, 4.0).min() for (n, f), run in ideal_mismatch.items() if n == name}
    assert min(offset[0.8], offset[1.2]) > 1e-3 > 100 * offset[1.0]


@pytest.mark.parametrize("factor", [0.8, 1.2])
def test_a_model_error_hurts_both_controllers_alike(ideal_mismatch, factor):
    pd, pr = ideal_mismatch["PD+G", factor], ideal_mismatch["PR+G", factor]
    assert pr.peak_error().max() / pd.peak_error().max() == pytest.approx(1.0, abs=0.2)


def test_sampled_and_continuous_pr_agree_to_a_few_percent_of_the_error(ideal_sampling):
    ideal, gaps = ideal_sampling
    assert gaps[params.SAMPLE_TIME].max() < 0.05 * ideal.peak_error().max()


def test_halving_the_sample_time_halves_the_gap_to_the_continuous_loop(ideal_sampling):
    _, gaps = ideal_sampling
    steps = sorted(gaps, reverse=True)
    for coarse, fine in zip(steps, steps[1:]):
        assert gaps[coarse] / gaps[fine] == pytest.approx([2.0, 2.0], rel=0.1)


def test_a_stiffer_pr_design_tracks_better_with_the_same_torques(ideal_runs):
    pr = ideal_runs["PR+G"]
    fast = simulate(PRG(tuning.pr_gains(params.PAPER_PR.nu, params.PAPER_PR.delta, 1000.0)))
    assert np.all(fast.peak_error() < 0.9 * pr.peak_error())
    assert np.abs(fast.tau).max(axis=0) == pytest.approx(np.abs(pr.tau).max(axis=0), rel=1e-2)


# The PR controller chapter.

def test_design_loop_error_falls_more_than_five_decades_in_a_quarter_second(pr_joint1):
    kP, kR, T, c, _ = pr_joint1
    t, e = error_dynamics.response(kP, kR, T, damping=c, e0=1.0, t_end=0.3, samples=1201)
    assert np.abs(e[t >= 0.25]).max() < 1e-5


def test_weighted_error_dies_below_sigma_and_grows_above(pr_joint1):
    kP, kR, T, c, sigma = pr_joint1
    t, e = error_dynamics.response(kP, kR, T, damping=c, e0=1.0, t_end=0.3, samples=1201)
    below, above = (np.abs(e) * np.exp(f * sigma * t) for f in (0.8, 1.2))
    assert below[-1] < 0.5 * below.max()
    assert above[-1] > 100 * above[t > 0.1][0]


def test_weighted_error_at_sigma_is_a_quadratic_the_triple_root(pr_joint1):
    kP, kR, T, c, sigma = pr_joint1
    t, e = error_dynamics.response(kP, kR, T, damping=c, e0=1.0, t_end=0.3, samples=1201)
    assert decay.weighted_fit_residual(t, e, sigma, degree=2, t_min=0.1) < 1e-6
    assert decay.weighted_fit_residual(t, e, sigma, degree=1, t_min=0.1) > 1e-2


def test_without_the_assumed_damping_the_loop_decays_at_under_a_tenth_of_sigma(pr_joint1):
    kP, kR, T, _, sigma = pr_joint1
    t, e = error_dynamics.response(kP, kR, T, damping=0.0, t_end=2.0, samples=8001)
    assert 0 < decay.peak_decay_rate(t, e, t_min=0.2) < 0.1 * sigma
    assert np.abs(e[t > 1.5]).max() > 1e-4         # it still rings after 1.5 s


# The tuning chapter.

def test_printed_gains_agree_with_the_rule_when_rounded_except_sigma():
    rows = tuning.printed_comparison(params.PRINTED_GAINS)
    assert {label for label, _, _, _, agrees in rows if not agrees} == {"PR+G sigma* [1/s]"}


def test_printed_sigma_is_the_rule_truncated():
    sigma = tuning.paper_pr_gains().sigma
    printed = [float(text) for _, _, attribute, texts in params.PRINTED_GAINS if attribute == "sigma"
               for text in texts]
    assert np.floor(sigma * 1e3) / 1e3 == pytest.approx(printed, abs=1e-12)


# The instructors' chapter.

def test_the_exercise_table_lists_every_exercise_of_the_book():
    root = pages.find_root(ROOT)
    sets = sum((root / f"{page}.md").read_text().count("```{exercise}") for page in pages.chapters(root))
    labels = [name for _, name, _ in pages.exercises(root)]
    assert len(labels) == sets == len(set(labels)) > 0
