"""The project's own files: licence and citation, and the wheel carries what the verbs need."""

from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_licence_is_the_declared_one() -> None:
    declared = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["license"]["text"]
    assert declared == "BSD-3-Clause"
    assert (ROOT / "LICENSE").read_text().startswith("BSD 3-Clause License")


def test_citation_names_the_software_and_the_thesis() -> None:
    text = (ROOT / "CITATION.cff").read_text()
    assert "cff-version: 1.2.0" in text and "naogait" in text
    assert "Contribución al Estudio del Equilibrio Dinámico de Robots Humanoides" in text
    assert "year: 2019" in text
    from naogait import __version__

    assert f"version: {__version__}" in text


def test_changelog_has_the_current_version() -> None:
    from naogait import __version__

    assert f"## {__version__}" in (ROOT / "CHANGELOG.md").read_text()


@pytest.mark.slow
def test_the_wheel_runs_the_demo_from_another_directory(tmp_path: Path) -> None:
    """Build the wheel, install it in a fresh virtual environment and run ``naogait demo``
    from a folder outside the repository."""
    dist = tmp_path / "dist"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", str(ROOT), "--no-deps", "-w", str(dist)],
        check=True,
        capture_output=True,
    )
    wheel = next(dist.glob("naogait-*.whl"))
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    pip = [str(venv / "bin" / "python"), "-m", "pip", "install", "-q"]
    subprocess.run(
        [*pip, "-c", str(ROOT / "constraints.txt"), str(wheel)], check=True, capture_output=True
    )
    work = tmp_path / "elsewhere"
    work.mkdir()
    run = subprocess.run(
        [str(venv / "bin" / "naogait"), "demo", "--trials", "4", "--no-pushes"],
        cwd=work,
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, run.stderr
    assert (work / "report" / "index.html").stat().st_size > 100_000
    assert (work / "build" / "nao.xml").exists()
