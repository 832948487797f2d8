"""The command lines of every program: one release version, a bad --log-level reported as bad input (exit 2),
`fluid bench --out` refusing, then with --force replacing, an existing file, `fluid bench`'s verdicts against the
1996 DFG bands and its progress line, and the "continue with" command printed on SIGINT repeating the --set overrides."""
import json
import os
import re
import subprocess
from pathlib import Path

import pytest

import cosim

PROGRAMS = ["dem", "fluid", "coupler", "drag_fluid"]
BAD_INPUT = 2


def run(bin_dir, program, *args, cwd=None):
    return subprocess.run([str(bin_dir / program), *map(str, args)], capture_output=True, text=True, timeout=300,
                          cwd=cwd)


@pytest.mark.parametrize("program", PROGRAMS)
def test_version_is_the_cmake_project_version(bin_dir, program):
    done = run(bin_dir, program, "--version")
    assert done.returncode == 0, done.stderr
    version = os.environ.get("COSIM_VERSION")
    assert version, "COSIM_VERSION (CMake's PROJECT_VERSION) is set by CTest"
    assert done.stdout.split()[0] == version


@pytest.mark.parametrize("command", [["dem", "run"], ["dem", "prepare"], ["fluid", "run"], ["coupler", "run"]])
def test_unknown_log_level_is_bad_input(bin_dir, tmp_path, command):
    program, sub = command
    done = run(bin_dir, program, sub, "no-such-scenario.yaml", "--log-level", "loud", cwd=tmp_path)
    assert done.returncode == BAD_INPUT, done.stderr
    assert f"{program}: --log-level: unknown level 'loud'" in done.stderr
    assert list(tmp_path.iterdir()) == []


def test_fluid_bench_refuses_an_existing_out_and_replaces_it_with_force(bin_dir, tmp_path):
    out = tmp_path / "b.h5"
    first = run(bin_dir, "fluid", "bench", "hydrostatic", "--out", out)
    assert first.returncode == 0, first.stderr
    previous = out.read_bytes()
    refused = run(bin_dir, "fluid", "bench", "hydrostatic", "--out", out)
    assert refused.returncode != 0 and "use --force" in refused.stderr
    assert out.read_bytes() == previous
    replaced = run(bin_dir, "fluid", "bench", "hydrostatic", "--out", out, "--force")
    assert replaced.returncode == 0, replaced.stderr
    assert out.read_bytes()[:8] == b"\x89HDF\r\n\x1a\n"


def test_force_never_replaces_a_file_that_is_not_a_previous_output(bin_dir, tmp_path):
    out = tmp_path / "notes.h5"
    out.write_bytes(b"not a run file")
    refused = run(bin_dir, "fluid", "bench", "hydrostatic", "--out", out, "--force")
    assert refused.returncode != 0
    assert out.read_bytes() == b"not a run file"


def test_following_the_continue_hint_after_sigint_keeps_the_overrides(bin_dir, tmp_path):
    import shlex
    import signal
    import time
    scenario = Path(__file__).resolve().parents[2] / "scenarios" / "default.yaml"
    start = subprocess.Popen([str(bin_dir / "dem"), "run", str(scenario), "--set", "material.friction=0.25",
                              "--set", "time.end=0.5", "--out", "a.h5", "--checkpoint", "c.h5"],
                             cwd=tmp_path, stderr=subprocess.PIPE, text=True)
    for line in start.stderr:          # "particles; dt = ...": set up, the time loop (which takes signals) is next
        if "dt =" in line:
            break
    time.sleep(0.5)
    start.send_signal(signal.SIGINT)
    rest = start.stderr.read()
    assert start.wait(timeout=120) == 130, rest
    hint = rest.split("continue with: ", 1)[1].splitlines()[0]
    words = shlex.split(hint)
    assert words[:2] == ["dem", "run"] and "material.friction=0.25" in words and "time.end=0.5" in words
    words = [str(bin_dir / "dem")] + words[1:-1] + ["b.h5"]
    following = subprocess.run(words, cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert following.returncode == 0, following.stderr
    assert "differs" not in following.stderr
    resolved = cosim.open_run(tmp_path / "b.h5").scenario
    assert resolved["material"]["friction"] == 0.25 and resolved["time"]["end"] == 0.5


DFG_2D1_BANDS = {"cd": [5.57, 5.59], "cl": [0.0104, 0.0110], "dp": [0.1172, 0.1176]}  # Schäfer & Turek (1996)


def test_fluid_bench_gives_a_verdict_against_each_1996_band(bin_dir):
    """dfg-2d1 at level 0: each of c_D, c_L, Δp carries the 1996 band and PASS exactly when its value is inside it,
    the boundary-integral values (for comparison only) carry none, and the table prints one line per band and the
    count inside."""
    done = run(bin_dir, "fluid", "bench", "dfg-2d1", "--level", "0", "--json")
    assert done.returncode == 0, done.stderr
    quantities = json.loads(done.stdout)["quantities"]
    for name, band in DFG_2D1_BANDS.items():
        q = quantities[name]
        assert q["band"] == band, name
        assert q["pass"] == (band[0] <= q["value"] <= band[1]), (name, q)
    assert "band" not in quantities["cd_boundary_integral"] and "pass" not in quantities["cl_boundary_integral"]
    table = run(bin_dir, "fluid", "bench", "dfg-2d1", "--level", "0")
    assert table.returncode == 0, table.stderr
    lines = [line.split() for line in table.stdout.splitlines() if line.strip().startswith(("PASS", "FAIL"))]
    passed = sum(quantities[name]["pass"] for name in DFG_2D1_BANDS)
    expected = [["PASS" if quantities[name]["pass"] else "FAIL", name] for name in DFG_2D1_BANDS]
    assert [line[:2] for line in lines[:-1]] == expected, table.stdout
    assert lines[-1][:3] == ["PASS:" if passed == 3 else "FAIL:", str(passed), "of"], table.stdout


def test_fluid_bench_shows_its_progress_on_stderr_up_to_the_end_time(bin_dir):
    """An unsteady case (dfg-2d3 at level 0, three steps of 0.01 s) prints a progress line on stderr whose last one
    is at the end time, 100 %; stdout stays the one JSON object."""
    done = run(bin_dir, "fluid", "bench", "dfg-2d3", "--level", "0", "--end-time", "0.03", "--dt", "0.01", "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["time_steps"] == 3
    lines = [line for line in done.stderr.splitlines() if line.startswith("t = ")]
    last = re.match(r"t = ([0-9.]+) s / ([0-9.]+) s \(100\.0 %\)", lines[-1] if lines else "")
    assert last and float(last[1]) == float(last[2]) == 0.03, done.stderr
