"""The command line: outputs, and one-line errors with exit code 2 on bad input."""

from __future__ import annotations

import json
from pathlib import Path

import mujoco
import pytest

from naogait.cli.main import main


def _run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["fk", "--set", "LKneePitch=3"], "LKneePitch = 3 rad is outside its range [-0.0923279"),
        (["fk", "--set", "LKnee=0.1"], "unknown joint 'LKnee'; valid joints: HeadYaw"),
        (["fk", "--set", "LKneePitch=abc"], "'abc' is not a number"),
        (["fk", "--set", "LKneePitch"], "expects JOINT=ANGLE"),
        (["fk", "--set", "LKneePitch=nan"], "must be finite"),
        (["fk", "--support", "middle"], "invalid choice"),
        (["fk", "--posture", "crouch"], "valid postures: zero, walk_init"),
        (["stand", "--duration", "-1"], "duration"),
        (["bogus"], "invalid choice"),
        ([], "required"),
        (["model", "--mjcf", "/no/such/dir/nao.xml"], "directory does not exist"),
    ],
)
def test_user_errors_are_one_line_exit_2(
    capsys: pytest.CaptureFixture[str], argv: list[str], needle: str
) -> None:
    code, out, err = _run(capsys, *argv)
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("naogait: error: ")
    assert needle in err
    assert "Traceback" not in err and out == ""


def test_model_writes_loadable_files(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    xml, urdf = tmp_path / "nao.xml", tmp_path / "nao.urdf"
    code, out, _ = _run(capsys, "model", "--mjcf", str(xml), "--urdf", str(urdf), "--json")
    assert code == 0
    info = json.loads(out)
    assert info["total_mass_kg"] == pytest.approx(5.30539)
    assert mujoco.MjModel.from_xml_path(str(xml)).nu == 23 + 2  # motors and the push actuators
    assert '<mimic joint="LHipYawPitch"' in urdf.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["nao.urdf", "nao.xml"]  # no temp left


def test_fk_json_and_degrees(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, "fk", "--posture", "zero", "--json")
    assert code == 0
    T = json.loads(out)["frames"]["T_sole_torso"]
    assert T[2][3] == pytest.approx(0.33309, abs=1e-12)  # legs straight
    code, out, _ = _run(capsys, "fk", "--posture", "zero", "--deg", "--set", "HeadYaw=90")
    assert code == 0 and "T_torso_head" in out


def test_stand(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, "stand", "--duration", "1", "--json")
    assert code == 0 and json.loads(out)["fell"] is False


@pytest.mark.slow
def test_demo(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    """The main job of ``make demo``: model files, checks, and the comparison with its
    robustness trials (fewer here; ``make demo`` runs 30 per gait and the push limits)."""
    code, _out, _ = _run(
        capsys,
        "demo",
        "--out",
        str(tmp_path / "b"),
        "--report",
        str(tmp_path),
        "--trials",
        "6",
        "--no-pushes",
    )
    assert code == 0
    summary = json.loads((tmp_path / "b" / "summary.json").read_text())
    assert summary["mdh_vs_mujoco_max_error"] < 1e-9
    assert summary["stand_5s"]["height_drift_m"] < 5e-3
    table = json.loads((tmp_path / "table.json").read_text())
    assert {r["gait"] for r in table["rows"]} == {
        "aldebaran",
        "double-support",
        "optimized",
        "fast",
    }
    for row in table["rows"]:
        assert 0.0 <= row["survival_rate"] <= 1.0 and row["robustness_trials"] == 6
    assert "naogait-replay-data" in (tmp_path / "index.html").read_text()


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["compare", "nope"], "valid presets"),
        (["simulate", "nope"], "valid presets"),
        (["zmp", "/no/file.toml"], "does not exist"),
        (["joints", "aldebaran", "--rate", "-3"], "rate"),
        (["export", "aldebaran", "--naoqi", "x", "--transition", "0"], "--transition"),
        (["analyze", "/no/rec.csv"], "recording /no/rec.csv: does not exist"),
        (["currents", "/no/log.csv"], "recording /no/log.csv: does not exist"),
        (["optimize", "--method", "de", "--params", "x_pini"], "has no default bounds"),
        (["optimize", "--method", "de", "--params", "dy_p", "--bounds", "3"], "low:high"),
        (["identify", "/no/joints.csv"], "does not exist"),
    ],
)
def test_every_verb_reports_user_errors_in_one_line(
    capsys: pytest.CaptureFixture[str], argv: list[str], needle: str
) -> None:
    code, _, err = _run(capsys, *argv)
    assert code == 2 and err.count("\n") == 1 and needle in err and "Traceback" not in err


def test_console_script_reports_a_broken_environment_in_one_line() -> None:
    """An invalid MUJOCO_GL makes ``import mujoco`` fail: the console script says so in one
    line on stderr and exits 2, without a traceback."""
    import os
    import subprocess
    import sys

    env = dict(os.environ, MUJOCO_GL="no-such-backend")
    code = "from naogait.cli.entry import entry; entry()"
    run = subprocess.run(
        [sys.executable, "-c", code, "simulate", "aldebaran"],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 2
    assert run.stdout == ""
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and "MUJOCO_GL=no-such-backend" in lines[0]
    assert "Traceback" not in run.stderr


def _keys(x: object) -> set[str]:
    if isinstance(x, dict):
        return set(x) | {k for v in x.values() for k in _keys(v)}
    if isinstance(x, list):
        return {k for v in x for k in _keys(v)}
    return set()


def test_json_outputs_are_labelled_and_in_radians(capsys: pytest.CaptureFixture[str]) -> None:
    """Every simulating verb's JSON says how it simulated (run, naogait's version, the model's
    digest) and carries angles in radians (no ``_deg`` key)."""
    from naogait.version import __version__

    for argv in (
        ["simulate", "elementary", "--json"],
        ["walk", "--velocity", "0.05,0,10", "--duration", "2", "--json"],
        ["gait", "aldebaran", "--json"],
        ["joints", "aldebaran", "--json"],
        ["zmp", "aldebaran", "--json"],
    ):
        code, out, _ = _run(capsys, *argv)
        info = json.loads(out)
        assert code == 0 and not {k for k in _keys(info) if k.endswith("_deg")}, argv
        if argv[0] in ("simulate", "walk"):  # the others plan, simulate nothing
            assert info["naogait"] == __version__ and info["run"] == "open loop"
            assert len(info["model_digest"]) == 16
