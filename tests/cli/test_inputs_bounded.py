"""Issue #26's cases, as a careless user types them: each gets one line and exit code 2 before
any work starts, or the right result; nothing is overwritten without --force; a fallen walk is
never reported as a delta_w*; warnings reach text mode."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import pytest

from naogait.cli.main import main


def _fails(capsys: pytest.CaptureFixture[str], argv: list[str], needle: str) -> str:
    capsys.readouterr()
    t = time.perf_counter()
    assert main(argv) == 2, argv
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("naogait: error: ") and needle in err, err
    assert "Traceback" not in err and "Warning" not in err
    assert time.perf_counter() - t < 10.0  # refused before the work (a generous bound)
    return err


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["walk", "--velocity", "0.1,0,0", "--duration", "1e9"], "naogait walks at most 900 s"),
        (["walk", "--velocity", "0.1,0,0", "--duration", "800"], "steps 1599 is beyond its limit"),
        (["walk", "--to", "100000,0,0"], "the target is too far for one plan"),
        (["gait", "aldebaran", "--rate", "0.001"], "must be at least 50 Hz"),
        (["joints", "aldebaran", "--rate", "0.5"], "must be at least 50 Hz"),
        (["simulate", "aldebaran", "--rate", "1"], "must be at least 50 Hz"),
        (["robustness", "aldebaran", "--seed", "-1"], "-1 must be between 0 and 4294967295"),
        (["optimize", "--seed", "-1"], "--seed: -1 must be between 0 and"),
        (["optimize", "--seed", "1099511627776"], "must be between 0 and 4294967295"),
        (["walk", "--to", "0.3,0,0", "--threads", "0"], "--threads: 0 must be between 1 and 256"),
        (["walk", "--to", "0.3,0,0", "--threads", "-1"], "--threads: -1 must be between 1"),
        (["export", "aldebaran", "--naoqi", "x", "--arm-swing", "1e308"], "within +-60 deg"),
        (["fk", "--set", "LHipYawPitch=0.1", "--set", "RHipYawPitch=0.2"], "are one motor"),
        (
            ["optimize", "--method", "nsga2", "--constraint", "speeed>=0.1"],
            "--constraint = 'speeed': valid objectives",
        ),
    ],
)
def test_bounded_before_work(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, argv: list[str], needle: str
) -> None:
    argv = [str(tmp_path / a) if a == "x" else a for a in argv]
    _fails(capsys, argv, needle)


def test_files_that_would_blow_up(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    sim = _write(tmp_path / "sim.toml", "timestep = 1e-7\n")
    _fails(capsys, ["simulate", "aldebaran", "--sim-config", str(sim)], "timestep = 1e-07")
    deep = _write(tmp_path / "deep.toml", "a = " + "[" * 50_000 + "]" * 50_000 + "\n")
    _fails(capsys, ["gait", str(deep)], "nests its tables or arrays too deeply")
    big = tmp_path / "big.csv"
    with big.open("wb") as fh:  # a sparse 300-MB recording: refused by its size, not read
        fh.truncate(300 * 1024 * 1024)
    for verb in ("analyze", "identify", "currents"):
        _fails(capsys, [verb, str(big)], "more than the 67108864 bytes naogait reads")
    pert = tmp_path / "p.toml"
    for text, needle in (
        ("[pushes]\nrange = [0, 1e9]\n", "must lie within [0, 10] N s"),
        ("[unevenness]\nrange = [0, 1000]\n", "must lie within [0, 20] mm"),
        ("[tilt]\nrange = [0, 89]\n", "must lie within [0, 10] deg"),
    ):
        _write(pert, text)
        _fails(capsys, ["robustness", "aldebaran", "--perturbations", str(pert)], needle)


def test_a_byte_order_mark_is_read(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    gait = tmp_path / "bom.toml"
    gait.write_bytes(b'\xef\xbb\xbfbase = "aldebaran"\nns = 4\n')
    assert main(["gait", str(gait), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["steps"] == 4


def test_nothing_is_overwritten_without_force(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    gait = _write(tmp_path / "g.toml", 'base = "aldebaran"\nns = 4  # my comment\n')
    mine = _write(tmp_path / "mine.csv", "keep me\n")
    for argv, flag in (
        (["gait", str(gait), "--csv", str(mine)], "--csv"),
        (["joints", str(gait), "--csv", str(mine)], "--csv"),
        (["model", "--mjcf", str(_write(tmp_path / "m.xml", "keep"))], "--mjcf"),
        (["zmp", str(gait), "--plot", str(_write(tmp_path / "z.png", "keep"))], "--plot"),
    ):
        _fails(capsys, argv, f"{flag} = '{tmp_path}")
        assert main([*argv, "--force"]) == 0
    assert mine.read_text() != "keep me\n"  # forced: overwritten
    # a verb never writes over its own input, even forced (it would drop the comments)
    _fails(capsys, ["gait", str(gait), "--toml", str(gait), "--force"], "the verb's own input")
    assert "# my comment" in gait.read_text()
    sim = tmp_path / "sim"
    sim.mkdir()
    _write(sim / "notes.txt", "mine")
    _fails(capsys, ["simulate", str(gait), "--out", str(sim)], "not empty (--force")
    _fails(capsys, ["gait", str(gait), "--plot", str(tmp_path / "no" / "x.png")], "directory")


def test_identify_refuses_to_overwrite(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, recording: Path
) -> None:
    out = _write(tmp_path / "id.toml", "mine\n")
    _fails(capsys, ["identify", str(recording), "-o", str(out)], "exists (--force to overwrite)")
    assert out.read_text() == "mine\n"
    assert main(["identify", str(recording), "-o", str(out), "--force"]) == 0


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from naogait.gait.presets import load
    from naogait.pipeline import prepare, run
    from tests.export.recording import write_recording

    g = run(prepare(load("aldebaran").params.replace(ns=4)))
    return write_recording(tmp_path_factory.mktemp("rec") / "r.csv", g.sim)


def test_warnings_reach_text_mode(capsys: pytest.CaptureFixture[str]) -> None:
    """walk --slope 10 walks, but the coupled IK leaves the swing foot off by more than its
    tolerance: the text output says so (before, only --json did)."""
    assert main(["walk", "--to", "0.5,0,0", "--slope", "10"]) == 0
    err = capsys.readouterr().err
    assert "warning:" in err and "IK-tolerance violation" in err


def test_negative_coordinates_as_typed(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["walk", "--to", "-0.2,0,0", "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["target"]["x_m"] == -0.2 and info["t_fall_s"] is None
    assert main(["walk", "--velocity", "-0.05,0,0", "--duration", "3", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["sim_final"]["x_m"] < 0


def test_a_fallen_walk_has_no_delta_w(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "r"
    argv = ["compare", "elementary", "aldebaran", "--out", str(out), "--trials", "0"]
    assert main([*argv, "--no-pushes", "--json"]) == 0
    rows = {r["gait"]: r for r in json.loads(capsys.readouterr().out)["rows"]}
    fell = rows["elementary"]
    assert fell["fell"] and fell["delta_w_sim_R_mm"] is None and fell["delta_w_fsr_L_mm"] is None
    assert fell["delta_w_model_R_mm"] > 0  # the model's index is of the plan, not the walk
    assert rows["aldebaran"]["delta_w_sim_R_mm"] > 0
    one = ["compare", "elementary", "--out", str(out), "--trials", "0", "--no-pushes", "--force"]
    assert main(one) == 0  # the text: the fallen walk's fall time, no delta_w* of the walk
    table = capsys.readouterr().out
    assert f"at {fell['t_fall_s']:.2f} s" in table


def test_outputs_label_the_run(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["simulate", "aldebaran", "--closed-loop", "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["run"] == "closed loop" and info["servos"] and info["naogait"]
    assert main(["stand", "--duration", "0.5"]) == 0
    assert "deg" in capsys.readouterr().out  # tilt in degrees in text
    assert main(["stand", "--duration", "0.5", "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert np.isfinite(info["max_tilt_rad"])  # radians in JSON
