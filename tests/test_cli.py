"""The command line: tables, JSON, exit codes; run as `prr` and as `python -m prr`."""
import json
import os
import subprocess
import sys

import pytest

from prr import cli, experiments, tuning

PRR = os.path.join(os.path.dirname(sys.executable), "prr")


def run(*args, module=False):
    command = [sys.executable, "-m", "prr", *args] if module else [PRR, *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=60)


@pytest.mark.parametrize("module", [False, True])
def test_tune_json_gives_section_v(module):
    result = run("tune", "--nu", "50", "45", "--delta", "0.7", "--kappa", "196", "--json", module=module)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert set(data) == {"kP", "kR", "T", "sigma"}
    g = tuning.paper_pr_gains()
    for key in data:
        assert data[key] == pytest.approx(list(getattr(g, key)), rel=1e-15)
    assert [round(x, 3) for x in data["kR"]] == [434.538, 368.070]


def test_tune_table(capsys):
    assert cli.main(["tune"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split()[0] == "joint" and len(lines) == 4
    assert lines[2].split() == ["1", "2696", "434.538", "0.02607", "73.354"]
    assert lines[3].split() == ["2", "2221", "368.070", "0.02853", "66.554"]


@pytest.mark.parametrize("args, message", [
    (["tune", "--nu", "-1"], "prr tune: error: nu must be > 0, got [-1]"),
    (["tune", "--delta", "-0.5"], "prr tune: error: delta must be >= 0"),
    (["tune", "--nu", "50", "--delta", "0.7", "--kappa", "-2000"], "prr tune: error: kappa must be > -nu^2"),
    (["tune", "--nu", "abc"], "prr tune: error: argument --nu: invalid float value: 'abc'"),
    (["tune", "--nu", "nan"], "prr tune: error: nu must be finite"),
    (["tune", "--bogus"], "prr: error: unrecognized arguments: --bogus"),
])
def test_bad_input_exits_2_with_one_line(args, message):
    result = run(*args)
    assert result.returncode == 2
    assert result.stdout == ""
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    assert result.stderr.startswith(message)


SUMMARY_KEYS = {"isi", "peak_error", "tau_rms", "power_above", "peak_hz", "saturation"}


@pytest.mark.parametrize("controller", ["pd", "pr"])
def test_simulate_json_prints_the_summary_metrics(controller):
    result = run("simulate", "--controller", controller, "--duration", "3", "--json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert SUMMARY_KEYS | {"controller", "omega_c", "encoder_counts_per_rev", "torque_limits",
                           "duration", "high_frequency"} == set(data)
    assert all(len(data[k]) == 2 for k in SUMMARY_KEYS)
    assert data["controller"] == {"pd": "PD+G", "pr": "PR+G"}[controller]
    assert data["omega_c"] == (300.0 if controller == "pd" else None)
    assert data["encoder_counts_per_rev"] == 1200 and data["torque_limits"] == [4.412, 0.294]
    assert all(0 <= s <= 1 for s in data["saturation"]) and all(p >= 10 for p in data["peak_hz"])


def test_simulate_options_change_the_bench(capsys):
    from prr import hardware, metrics
    assert cli.main(["simulate", "--controller", "pd", "--wc", "none", "--encoder-ppr", "1000",
                     "--no-saturation", "--duration", "2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["omega_c"] is None and data["encoder_counts_per_rev"] == 4000
    # without limits the summary reports the time the torque spends beyond them
    assert data["torque_limits"] is None and data["saturation"][1] > 0
    from prr import params
    enc = params.Encoder(ppr=1000)
    bench = hardware.Bench.paper(encoder=enc, noise=hardware.BENCH_NOISE_COUNTS * enc.resolution, saturation=None)
    expected = metrics.summary(experiments.run(bench, bench.pd(None), 2.0))
    assert data["isi"] == pytest.approx(expected["isi"], rel=1e-12)


def test_simulate_table(capsys):
    assert cli.main(["simulate", "--controller", "pr", "--duration", "2"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("PR+G, 2 s") and lines[1].split()[:2] == ["measure", "unit"]
    assert len(lines) == 9


def test_figures_writes_figure_1_and_figures_3_to_18(tmp_path):
    out = tmp_path / "figs"
    result = run("figures", "--out", str(out), "--duration", "2")
    assert result.returncode == 0, result.stderr
    names = sorted(p.name for p in out.iterdir())
    assert names == ["fig01.png"] + [f"fig{n:02d}.png" for n in range(3, 19)]
    assert all((out / n).read_bytes().startswith(b"\x89PNG") for n in names)
    assert result.stderr == ""           # no progress bar into a pipe or a log


@pytest.mark.parametrize("args, message", [
    (["simulate"], "prr simulate: error: the following arguments are required: --controller"),
    (["simulate", "--controller", "pid"], "prr simulate: error: argument --controller: invalid choice"),
    (["simulate", "--controller", "pr", "--wc", "100"], "prr simulate: error: --wc applies to --controller pd only"),
    (["simulate", "--controller", "pd", "--wc", "abc"], "prr simulate: error: argument --wc: invalid cut-off"),
    (["simulate", "--controller", "pd", "--wc", "-5"], "prr simulate: error: omega_c must be > 0"),
    (["simulate", "--controller", "pd", "--encoder-ppr", "0"], "prr simulate: error: encoder-ppr must be > 0"),
    (["simulate", "--controller", "pd", "--encoder-ppr", "1.5"], "prr simulate: error: argument --encoder-ppr"),
    (["simulate", "--controller", "pd", "--duration", "-1"], "prr simulate: error: duration must be > 0"),
    (["simulate", "--controller", "pd", "--duration", "0.0005"], "prr simulate: error: duration must be a whole number"),
    (["figures"], "prr figures: error: the following arguments are required: --out"),
    (["figures", "--out", "/proc/prr-figs"], "prr figures: error: cannot write into --out"),
])
def test_bench_commands_bad_input_exits_2_with_one_line(args, message):
    result = run(*args)
    assert result.returncode == 2
    assert result.stdout == ""
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    assert result.stderr.startswith(message), result.stderr


@pytest.mark.parametrize("args", [[], ["--help"]])
def test_bare_prr_prints_the_usage_and_the_commands(args):
    result = run(*args)
    assert result.returncode == 0 and result.stderr == ""
    assert result.stdout.startswith("usage: prr [-h] [--version]")
    for command in ("tune", "simulate", "figures"):
        assert command in result.stdout


def test_version():
    import importlib.metadata

    result = run("--version")
    assert result.returncode == 0
    assert result.stdout == f"prr {importlib.metadata.version('prr')}\n"


def test_a_closed_pipe_ends_quietly():
    """The reader closes its end before prr writes (as `head` does after its lines)."""
    with subprocess.Popen([PRR, "tune"], stdout=subprocess.PIPE, stderr=subprocess.PIPE) as process:
        process.stdout.close()
        stderr = process.stderr.read().decode()
        assert process.wait(timeout=60) == 141
    assert stderr == ""
