"""Every claim the book makes about numbers, as a named test calling the same functions as the chapter."""
import numpy as np
import pytest

from prr import decay, experiments, hardware, metrics, tuning

# --- hardware, comparison, assumptions chapters ---
# The runs are the chapters' own: 25 s each, the same functions with the same arguments,
# computed once per session.

BENCH_PAIR = experiments.SETTINGS[0], experiments.SETTINGS[3]          # hardware.md
BENCH_PD, BENCH_PR = BENCH_PAIR[0][0], BENCH_PAIR[1][0]
PD300, PD100, PDRAW, PR = (s[0] for s in experiments.SETTINGS)         # comparison.md
ASSUMPTION_SETTINGS = [experiments.SETTINGS[i] for i in (0, 1, 3)]     # assumptions.md
ASSUMPTION_PPR = (75, 300, 1200, 4800, 19200)


@pytest.fixture(scope="module")
def bench_effects_summaries():
    """hardware.md: each effect alone (and all), PD+G (omega_c = 300) and PR+G."""
    alone = experiments.effects_one_at_a_time(settings=BENCH_PAIR)
    return {effect: metrics.summaries(runs) for effect, runs in alone.items()}


@pytest.fixture(scope="module")
def bench_claims():
    """comparison.md: the four settings on the full bench and their claim quantities."""
    return experiments.comparison_claims(experiments.comparison())


@pytest.fixture(scope="module")
def assumption_mass():
    return {f: metrics.summaries(runs)
            for f, runs in experiments.mass_scaling((0.8, 1.0, 1.2), settings=ASSUMPTION_SETTINGS).items()}


@pytest.fixture(scope="module")
def assumption_resolution():
    return {n: metrics.summaries(runs)
            for n, runs in experiments.encoder_sweep(ASSUMPTION_PPR, settings=ASSUMPTION_SETTINGS).items()}


@pytest.fixture(scope="module")
def assumption_gains():
    return tuning.paper_pr_gains()


# hardware.md, "Each effect alone"

def test_encoder_alone_gives_pd_over_10x_the_torque_power_of_pr_on_joint_1(bench_effects_summaries):
    s = bench_effects_summaries["encoder"]
    assert s[BENCH_PD]["power_above"][0] > 10 * s[BENCH_PR]["power_above"][0]


def test_encoder_alone_raises_the_pd_peak_error_of_joint_2(bench_effects_summaries):
    s = bench_effects_summaries
    assert s["encoder"][BENCH_PD]["peak_error"][1] > s["ideal"][BENCH_PD]["peak_error"][1]


def test_encoder_alone_costs_pr_more_peak_error_than_pd_on_joint_1(bench_effects_summaries):
    s = bench_effects_summaries["encoder"]
    assert s[BENCH_PR]["peak_error"][0] > s[BENCH_PD]["peak_error"][0]


# comparison.md, "The paper's claims, checked"

def test_pd_with_wc_100_has_a_smaller_isi_than_pr_on_both_joints(bench_claims):
    s = bench_claims.summaries
    assert np.all(np.array(s[PD100]["isi"]) < s[PR]["isi"])


def test_nominal_pd_has_a_smaller_isi_than_pr_on_joint_1_and_a_larger_on_joint_2(bench_claims):
    s = bench_claims.summaries
    assert s[PD300]["isi"][0] < s[PR]["isi"][0] and s[PD300]["isi"][1] > s[PR]["isi"][1]


def test_pr_torque_power_above_10hz_is_10x_below_every_pd_setting(bench_claims):
    assert set(bench_claims.power_ratio) == {PD300, PD100, PDRAW}
    assert all(np.all(ratio > 10) for ratio in bench_claims.power_ratio.values())


def test_pr_torque_is_over_80_percent_below_10hz_and_more_so_than_the_best_pd(bench_claims):
    low = bench_claims.low_share
    assert np.all(low[PR] > 0.8) and np.all(low[PR] > low[PD100])


@pytest.mark.parametrize("measure", ["isi", "power_above", "saturation", "peak_error"])
def test_unfiltered_pd_is_worst_of_all_four_on_both_joints(bench_claims, measure):
    s = bench_claims.summaries
    for j in range(2):
        assert s[PDRAW][measure][j] >= max(one[measure][j] for one in s.values())


def test_pr_ripple_above_5hz_exceeds_that_of_pd_with_wc_100(bench_claims):
    assert np.all(bench_claims.ripple[PR] > bench_claims.ripple[PD100])


# assumptions.md, "Decay rate against the plant's damping"

@pytest.mark.parametrize("j", [0, 1])
def test_design_damping_gives_back_sigma_star(assumption_gains, j):
    g = assumption_gains
    rate = decay.loop_rates(g.kP[j], g.kR[j], g.T[j], g.damping[j]).continuous
    assert abs(rate - g.sigma[j]) < 1e-3 * g.sigma[j]


@pytest.mark.parametrize("j", [0, 1])
def test_no_plant_damping_gives_a_faster_decay_than_sigma_star(assumption_gains, j):
    g = assumption_gains
    c = np.linspace(0, 1.5 * g.damping[j], 61)
    best = decay.rate_curves(g.kP[j], g.kR[j], g.T[j], c)["continuous (rightmost root)"].max()
    assert best <= g.sigma[j] * (1 + 1e-6)


@pytest.mark.parametrize("j", [0, 1])
def test_real_loop_on_the_bench_reaches_under_a_fifth_of_sigma_star(assumption_gains, j):
    g = assumption_gains
    real = decay.loop_rates(g.kP[j], g.kR[j], g.T[j], hardware.effective_damping()[j]).sampled_round
    assert 0 < real < 0.2 * g.sigma[j]


def test_arm_at_rest_decays_as_the_sampled_loop_predicts_when_damped():
    free = experiments.damping_decay(fractions=(0.0, 0.25, 0.5, 0.75, 1.0), e0=0.01)
    err = np.abs(free.simulated - free.predicted)[1:] / free.predicted[1:]
    assert np.max(err) < 0.05


# assumptions.md, "A wrong model: masses off by 20 %"

@pytest.mark.parametrize("factor", [0.8, 1.0, 1.2])
def test_pr_torque_power_stays_10x_below_pd_with_a_wrong_mass_model(assumption_mass, factor):
    sm = assumption_mass[factor]
    for label in sm:
        if label != PR:
            assert all(sm[label]["power_above"][j] > 10 * sm[PR]["power_above"][j] for j in range(2))


@pytest.mark.parametrize("factor", [0.8, 1.0, 1.2])
def test_pr_never_saturates_with_a_wrong_mass_model(assumption_mass, factor):
    assert assumption_mass[factor][PR]["saturation"] == [0.0, 0.0]


@pytest.mark.parametrize("factor", [0.8, 1.2])
def test_masses_off_by_20_percent_triple_the_isi_of_joint_1_for_every_controller(assumption_mass, factor):
    exact = assumption_mass[1.0]
    for label, s in assumption_mass[factor].items():
        assert s["isi"][0] > 3 * exact[label]["isi"][0]


# assumptions.md, "Encoder resolution"

def test_torque_power_falls_10_to_25x_per_4x_finer_encoder(assumption_resolution):
    power1 = metrics.across(assumption_resolution, "power_above", 1)
    for label, p in power1.items():
        steps = np.array(p[1:-1]) / p[2:]
        assert np.all((steps > 10) & (steps < 25)), (label, steps)


def test_filtered_pd_tracks_better_than_pr_with_the_finest_encoder(assumption_resolution):
    finest = assumption_resolution[ASSUMPTION_PPR[-1]]
    for label in (PD300, PD100):
        assert all(finest[label]["isi"][j] < finest[PR]["isi"][j] for j in range(2))


def test_half_sigma_star_takes_over_half_the_design_damping(assumption_gains):
    g = assumption_gains
    c_half = decay.damping_for_rate(g.kP[0], g.kR[0], g.T[0], g.sigma[0] / 2, c_max=g.damping[0])
    assert 0.5 * g.damping[0] < c_half < g.damping[0]
