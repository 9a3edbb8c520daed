"""Every claim the book makes about numbers, as a named test calling the same functions as the chapter."""
import numpy as np
import pytest

from prr import experiments

# --- hardware, comparison, assumptions chapters ---
# The runs are the chapters' own: 25 s each, the same functions with the same arguments,
# computed once per session.

PD300, PD100, PDRAW, PR = (s[0] for s in experiments.SETTINGS)         # comparison.md


@pytest.fixture(scope="module")
def bench_claims():
    """comparison.md: the four settings on the full bench and their claim quantities."""
    return experiments.comparison_claims(experiments.comparison())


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
