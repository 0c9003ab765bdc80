"""Every command once as a real subprocess of the installed ``rotframe`` script."""

import json
import os
import subprocess
import sys

import pytest

from rotframe.core import fall

ROTFRAME = os.path.join(os.path.dirname(sys.executable), "rotframe")


def rotframe(*args, env=None):
    return subprocess.run([ROTFRAME, *args], capture_output=True, text=True, timeout=900,
                          env={**os.environ, "NO_COLOR": "1", **(env or {})})


@pytest.mark.parametrize("args", [
    ["fall", "--height", "100", "--lat", "45"],
    ["launch", "--speed", "100", "--angle", "45", "--lat", "45", "--azimuth", "N"],
    ["launch", "--height", "100", "--lat", "-30"],
    ["range", "--speed", "300km/h", "--lat", "45N"],
    ["foucault", "--length", "67", "--lat", "48d51m24sN"],
    ["plumb", "--lat=-90:90:45"],
    ["forces", "--lat", "45", "--velocity", "0,100,0", "--mass", "2"],
    ["demo"],
])
def test_each_command_runs_as_a_subprocess(args):
    table = rotframe(*args)
    assert table.returncode == 0 and table.stdout.strip()
    assert all(line.startswith("rotframe ") and ": warning: " in line for line in table.stderr.splitlines())
    records = rotframe(*args, "--json")
    assert records.returncode == 0
    assert all(json.loads(line)["command"] for line in records.stdout.splitlines())


def test_exit_status_and_streams_of_a_bad_call():
    done = rotframe("fall", "--height", "-1", "--lat", "45")
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr == "rotframe fall: error: --height: -1 is out of range; expected a height from 1e-9 m to 1e8 m\n"


def test_json_from_the_script_matches_the_core():
    done = rotframe("fall", "--height", "100", "--lat", "45", "--json")
    assert json.loads(done.stdout)["east_exact_m"] == fall.fall_from_rest(100.0, 45.0).east_exact_m


@pytest.mark.parametrize("args", [["plumb", "--lat=-90:90:0.001", "--csv"], ["demo"], ["derive", "parabola"]])
def test_closed_pipe_is_quiet(args):
    command = " ".join(f"'{a}'" for a in [ROTFRAME, *args])
    done = subprocess.run(f"{command} | head -n 2; exit ${{PIPESTATUS[0]}}", shell=True, executable="/bin/bash",
                          capture_output=True, text=True, timeout=900)
    assert len(done.stdout.splitlines()) == 2 and done.stderr == ""
    assert done.returncode in (0, 1)  # 1: the reader left early (EPIPE), as Python documents
