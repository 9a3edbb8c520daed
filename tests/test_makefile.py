"""The Makefile on a fresh machine: what is missing stops make at once, in one line.

Each case runs make in a scratch venv directory, so nothing in .venv is touched.
"""
import os
import subprocess
import sys

import pytest

from conftest import ROOT


def make(tmp_path, *args, path=None):
    env = dict(os.environ)
    if path is not None:
        env["PATH"] = f"{path}:{env['PATH']}"
    return subprocess.run(["make", "--no-print-directory", "-C", str(ROOT), f"VENV={tmp_path / 'venv'}", *args],
                          capture_output=True, text=True, timeout=60, env=env)


def own_lines(result):
    """stderr without make's own closing `make: *** [...] Error 1` line."""
    return [line for line in result.stderr.splitlines() if "***" not in line]


def test_a_python_too_old_stops_before_anything_is_installed(tmp_path):
    result = make(tmp_path, "venv", f"PYTHON={sys.executable}", "PYTHON_MIN=3.99")
    assert result.returncode != 0
    version = ".".join(map(str, sys.version_info[:3]))
    assert own_lines(result) == [f"make: {sys.executable} is Python {version}; the book needs "
                                 "Python 3.99 or newer (make PYTHON=/path/to/python3)"]
    assert not (tmp_path / "venv").exists()


def test_a_missing_python_is_named(tmp_path):
    result = make(tmp_path, "venv", "PYTHON=no-such-python3")
    assert result.returncode != 0
    assert own_lines(result) == ["make: 'no-such-python3' is not found: the book needs Python 3.11 or newer "
                                 "(make PYTHON=/path/to/python3)"]


def test_this_python_passes_the_check(tmp_path):
    # `make -n` prints the commands; the check itself is run here with this interpreter.
    printed = make(tmp_path, "-n", "venv", f"PYTHON={sys.executable}").stdout
    check = next(line for line in printed.splitlines() if " -c " in line)
    code = check.split(" -c ", 1)[1].strip().strip('"')
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).returncode == 0


@pytest.fixture
def fake_bin(tmp_path):
    """A directory of stand-ins: `id` says we are not root, `apt-get` must not be called."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for name, body in {"id": "echo 1000", "apt-get": "echo apt-get called >&2; exit 100"}.items():
        script = bin_dir / name
        script.write_text(f"#!/bin/sh\n{body}\n")
        script.chmod(0o755)
    return bin_dir


def test_a_missing_browser_without_root_is_one_line_and_no_apt(tmp_path, fake_bin):
    result = make(tmp_path, "browser", "CHROMIUM=no-such-browser", path=fake_bin)
    assert result.returncode != 0
    assert own_lines(result) == ["make: 'no-such-browser' is missing: install Debian's 'chromium' package "
                                 "(as root: apt-get install chromium)"]


def test_as_root_a_failed_apt_get_still_ends_in_the_one_line(tmp_path, fake_bin):
    (fake_bin / "id").write_text("#!/bin/sh\necho 0\n")
    result = make(tmp_path, "browser", "CHROMIUM=no-such-browser", path=fake_bin)
    assert result.returncode != 0
    assert own_lines(result) == ["apt-get called",
                                 "make: 'no-such-browser' is missing: install Debian's 'chromium' package "
                                 "(as root: apt-get install chromium)"]
