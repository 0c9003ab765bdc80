"""The README's examples are true, and CI runs the README's test command."""

import pathlib
import re
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
import readme_examples  # noqa: E402

README = (ROOT / "README.md").read_text(encoding="utf-8")
EXAMPLES = list(readme_examples.examples(README))


def test_every_command_has_an_example():
    commands = {cmd.split()[1] for cmd, _ in EXAMPLES}
    assert {"fall", "launch", "range", "foucault", "plumb", "forces"} <= commands
    assert any("| jq" in cmd for cmd, _ in EXAMPLES)


@pytest.mark.parametrize("command, shown", EXAMPLES, ids=[cmd for cmd, _ in EXAMPLES])
def test_example_output_matches(command, shown):
    actual = readme_examples.run(command)
    assert readme_examples.same(actual, shown), f"run `python scripts/readme_examples.py` to update:\n{actual}"


def test_number_tolerance_is_only_for_full_precision():
    assert readme_examples.same("0.015523938388818053", "0.01552393838881805")
    assert not readme_examples.same("1.55 cm", "1.56 cm")
    assert not readme_examples.same("0.015523938388818053 east", "0.01552393838881805 west")


def setup_commands():
    return re.findall(r"```sh\n(.*?)\n```", README.split("## Set up", 1)[1].split("\n## ", 1)[0], re.DOTALL)


def test_two_setup_commands_one_runs_the_demo_one_the_tests():
    demo, tests = setup_commands()
    assert demo.endswith("rotframe demo") and "pytest" in tests


def test_ci_runs_the_readme_test_command_verbatim():
    _demo, tests = setup_commands()
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert tests in ci.splitlines()
