"""``make lab`` installs the students' set only (requirements.txt), ``make test`` and ``make
lint`` the developers' (requirements-dev.txt): what each target would run (``make -n``) on a
machine with no ``.venv`` yet, and on one with the developers' set already."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

pytestmark = pytest.mark.skipif(shutil.which("make") is None, reason="needs make")


def dry_run(target: str, venv: Path) -> str:
    done = subprocess.run(["make", "-n", target, f"VENV={venv}"], cwd=ROOT, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return done.stdout


def students_set() -> str:
    """requirements.txt's one requirement, ``.[notebooks,present,...]``."""
    (line,) = [line for line in (ROOT / "requirements.txt").read_text().splitlines()
               if line and not line.startswith("#")]
    assert line.startswith(".[notebooks,present")
    return line


@pytest.mark.parametrize("target", ["lab", "exercises", "practice", "present", "figures"])
def test_a_students_target_installs_the_students_set_only(target, tmp_path):
    commands = dry_run(target, tmp_path / "venv")
    assert f'-e "{students_set()}"' in commands
    assert "requirements-dev.txt" not in commands and "[dev]" not in commands


@pytest.mark.parametrize("target", ["venv", "test", "lint"])
def test_a_developers_target_installs_the_developers_set(target, tmp_path):
    commands = dry_run(target, tmp_path / "venv")
    assert "-r requirements-dev.txt" in commands and "notebooks,present" not in commands


def test_with_the_developers_set_installed_a_students_target_installs_nothing(tmp_path):
    stamp = tmp_path / "venv" / "bin" / ".installed"
    stamp.parent.mkdir(parents=True)
    stamp.touch()  # newer than pyproject.toml and the requirements
    commands = dry_run("lab", tmp_path / "venv")
    assert "pip install" not in commands and "jupyter lab" in commands


def test_the_developers_set_holds_the_students_and_the_tools():
    text = (ROOT / "pyproject.toml").read_text()
    dev = re.search(r"^dev = \[(.*)\]", text, re.M).group(1)
    test = re.search(r"^test = \[\n(.*?)^\]", text, re.M | re.S).group(1)
    assert '"planar3r[test]"' in dev and "mypy" in dev and "ruff" in dev
    assert '"planar3r[present' in test and "pytest" in test
