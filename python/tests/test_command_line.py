# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""`python3 -m cgal_nonlocal_smoothing` is the nonlocal_smooth tool (NONLOCAL_SMOOTH_TOOL, set by
CTest): the same --help, messages and exit codes but for the program's name, the same output files
byte for byte, and the same file safety (atomic write, the input never overwritten, Ctrl-C writes
nothing)."""

import io
import os
import subprocess
import sys

import numpy as np
import pytest

from cgal_nonlocal_smoothing import _command_line, _core
from conftest import noisy_cube

MODULE = [sys.executable, "-m", "cgal_nonlocal_smoothing"]


@pytest.fixture(scope="module")
def tool():
    path = os.environ.get("NONLOCAL_SMOOTH_TOOL")
    assert path and os.access(path, os.X_OK), "NONLOCAL_SMOOTH_TOOL must name the built nonlocal_smooth tool"
    return path


def as_tool(text):
    """The module's text with the tool's names."""
    text = text.replace(_command_line.USAGE_NAME, "nonlocal_smooth")
    return "\n".join(line.replace(_command_line.NAME, "nonlocal_smooth", 1) if line.startswith(_command_line.NAME) else line
                     for line in text.split("\n"))


def run(command, cwd, **env):
    return subprocess.run(command, cwd=cwd, capture_output=True, text=True, env=dict(os.environ, **env))


def write_ply_with_colours(path, points):
    rng = np.random.default_rng(5)
    colours = rng.integers(0, 256, size=(len(points), 3))
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\ncomment a noisy cube\nelement vertex %d\n" % len(points))
        f.write("property double x\nproperty double y\nproperty double z\n")
        f.write("property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n")
        for p, c in zip(points, colours):
            f.write("%.17g %.17g %.17g %d %d %d\n" % (*p, *c))


@pytest.fixture
def inputs(tmp_path):
    points = noisy_cube(800, seed=7) * 2.0
    np.savetxt(tmp_path / "in.xyz", points, fmt="%.17g")
    write_ply_with_colours(tmp_path / "in.ply", points)
    return tmp_path


def test_help_and_version_are_the_tools(tool, tmp_path):
    for option in ["--help", "--version"]:
        ours, theirs = run(MODULE + [option], tmp_path), run([tool, option], tmp_path)
        assert ours.returncode == theirs.returncode == 0
        assert as_tool(ours.stdout) == theirs.stdout
    assert run(MODULE + ["--help"], tmp_path).stdout.startswith("Usage: python3 -m cgal_nonlocal_smoothing INPUT OUTPUT")


ERRORS = [
    [],
    ["in.xyz"],
    ["in.xyz", "out.xyz", "-k", "2"],
    ["in.xyz", "out.xyz", "--bogus"],
    ["in.xyz", "out.xyz", "--variant", "paper", "--peer-window", "100"],
    ["in.xyz", "out.xyz", "--theta", "0.01"],
    ["in.xyz", "out.xyz", "--binary"],
    ["in.xyz", "in.xyz"],
    ["in.xyz", "in.ply"],
    ["in.xyz", "out.obj"],
    ["missing.xyz", "out.xyz"],
    ["in.xyz", "out.pwn"],
    ["in.xyz", "--in-place", "--force"],
    ["in.ply", "out.ply", "--variant", "paper", "--tile-points", "100"],
]


@pytest.mark.parametrize("args", ERRORS, ids=[" ".join(a) or "nothing" for a in ERRORS])
def test_errors_are_the_tools(tool, inputs, args):
    before = {p.name: p.read_bytes() for p in inputs.iterdir()}
    ours, theirs = run(MODULE + args, inputs), run([tool] + args, inputs)
    assert ours.returncode == theirs.returncode != 0
    assert as_tool(ours.stderr) == theirs.stderr
    assert ours.stderr.startswith("cgal_nonlocal_smoothing: error: ")
    assert {p.name: p.read_bytes() for p in inputs.iterdir()} == before


def summary_without_times(text):
    return [line for line in as_tool(text).splitlines() if not line.lstrip().startswith("time (s)")]


OUTPUTS = [
    ("in.ply", "out.ply", ["-k", "12"]),
    ("in.ply", "out.ply", ["-k", "12", "--binary", "--sequential"]),
    ("in.xyz", "out.xyz", ["--variant", "paper", "-k", "12", "--theta", "0.02"]),
    ("in.xyz", "out.off", ["-k", "12", "-n", "1", "--threads", "2"]),
    ("in.ply", "out.ply", ["-k", "12", "--tile-points", "300"]),
]


@pytest.mark.parametrize("source, target, options", OUTPUTS, ids=[" ".join(o[2]) for o in OUTPUTS])
def test_output_equals_the_tools_byte_for_byte(tool, inputs, source, target, options):
    (inputs / "ours").mkdir()
    (inputs / "theirs").mkdir()
    ours = run(MODULE + [source, "ours/" + target] + options, inputs)
    theirs = run([tool, source, "theirs/" + target] + options, inputs)
    assert ours.returncode == theirs.returncode == 0, ours.stderr
    assert (inputs / "ours" / target).read_bytes() == (inputs / "theirs" / target).read_bytes()
    assert summary_without_times(ours.stdout.replace("ours/", "theirs/")) == summary_without_times(theirs.stdout)
    assert os.listdir(inputs / "ours") == [target]


def test_the_result_is_smooth_of_the_points(inputs):
    assert run(MODULE + ["in.xyz", "out.xyz", "-k", "12", "--quiet"], inputs).returncode == 0
    from cgal_nonlocal_smoothing import smooth

    assert np.array_equal(np.loadtxt(inputs / "out.xyz"), smooth(np.loadtxt(inputs / "in.xyz"), k=12))


def test_ctrl_c_writes_nothing_and_keeps_the_old_output(tool, inputs):
    (inputs / "out.ply").write_bytes(b"the user's file")
    before = sorted(os.listdir(inputs))
    for command in (MODULE, [tool]):
        r = run(command + ["in.ply", "out.ply", "--force", "-k", "12"], inputs, NONLOCAL_SMOOTH_TEST_INTERRUPT="1")
        assert r.returncode == 130
        assert r.stderr.rstrip().endswith(": interrupted, output not written")
        assert (inputs / "out.ply").read_bytes() == b"the user's file"
        assert sorted(os.listdir(inputs)) == before


def test_in_place_replaces_the_input_atomically(tool, inputs):
    expected = run([tool, "in.ply", "expected.ply", "-k", "12", "-q"], inputs)
    assert expected.returncode == 0
    r = run(MODULE + ["in.ply", "--in-place", "-k", "12", "-q"], inputs)
    assert r.returncode == 0 and r.stdout == "" and r.stderr == ""
    assert (inputs / "in.ply").read_bytes() == (inputs / "expected.ply").read_bytes()


class Recorder:
    def __init__(self):
        self.calls = []

    def begin(self, stage):
        self.calls.append(("begin", stage))

    def update(self, fraction):
        self.calls.append(("update", fraction))

    def end(self, ok):
        self.calls.append(("end", ok))

    def abandon(self):
        self.calls.append(("abandon",))


def test_progress_display_sees_every_stage(inputs, capsys, monkeypatch):
    recorder = Recorder()
    monkeypatch.chdir(inputs)
    code = _core._run_command_line(["in.xyz", "out.xyz", "-k", "12"], name="x", usage_name="x", progress=recorder,
                                   stderr_is_terminal=False)
    assert code == 0
    stages = [c[1] for c in recorder.calls if c[0] == "begin"]
    assert stages == ["reading", "smoothing", "writing"]
    assert [c for c in recorder.calls if c[0] == "end"] == [("end", True)] * 3
    updates = [c[1] for c in recorder.calls if c[0] == "update"]
    assert len(updates) > 5 and updates == sorted(updates) and 0 <= updates[0] and updates[-1] <= 1
    # The summary went through sys.stdout, so Python sees it.
    assert capsys.readouterr().out.startswith("x: in.xyz -> out.xyz\n")


def test_quiet_shows_no_progress(inputs, capsys, monkeypatch):
    recorder = Recorder()
    monkeypatch.chdir(inputs)
    assert _core._run_command_line(["in.xyz", "out.xyz", "-q"], name="x", usage_name="x", progress=recorder,
                                   stderr_is_terminal=True) == 0
    assert recorder.calls == []
    assert capsys.readouterr() == ("", "")


def test_tqdm_bar(tmp_path):
    pytest.importorskip("tqdm", reason="the progress bar needs tqdm (Debian: python3-tqdm)")
    out = io.StringIO()
    bar = _command_line.Tqdm_progress(file=out)
    bar.begin("smoothing")
    for f in (0.1, 0.5, 0.42, 0.9):
        bar.update(f)
    bar.end(True)
    bar.begin("writing")
    bar.end(False)
    text = out.getvalue()
    assert "smoothing" in text and "100%" in text and "interrupted" in text
