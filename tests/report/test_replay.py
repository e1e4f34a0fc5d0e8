"""The 3D replay's data and file: poses from MuJoCo's kinematics equal the simulation's own
records, the page is self-contained and small enough. Tolerances: the packed frames' step
(1e-4 m: 0.05 mm at most)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.pipeline import run
from naogait.report.packing import unpack_frames
from naogait.report.replay import replay_data
from naogait.report.replay_html import replay_page, three_version


def _floats(packed: dict[str, object]) -> np.ndarray:
    return unpack_frames(packed).ravel()


@pytest.fixture(scope="module")
def walk():  # type: ignore[no-untyped-def]
    return run("double-support")


def test_poses_are_the_simulated_and_planned_ones(walk) -> None:  # type: ignore[no-untyped-def]
    d = replay_data(walk)
    r = walk.sim
    assert d["frames"] == len(np.arange(0, r.t[-1] + 1e-9, 1 / d["fps"]))
    poses = _floats(d["sim"]).reshape(d["frames"], d["bodies"], 7)
    t = np.arange(d["frames"]) / d["fps"]
    k = np.abs(r.t[None, :] - t[:, None]).argmin(axis=1)  # the nearest record
    names = {g["name"] for g in d["geoms"]}
    assert {"torso_geom", "head_geom", "l_sole_geom", "r_sole_geom"} <= names
    torso = next(g["b"] for g in d["geoms"] if g["name"] == "torso_geom")
    np.testing.assert_allclose(poses[:, torso, :3], r.torso_pos[k], atol=5.001e-5)
    # a sole body: MuJoCo's FK of (torso pose, joint angles) lands on the recorded sole
    sole = next(g["b"] for g in d["geoms"] if g["name"] == "l_sole_geom")
    geom = next(g for g in d["geoms"] if g["name"] == "l_sole_geom")
    assert np.abs(poses[:, sole, :3] - r.sole_pos[k, 0]).max() < 0.01 + np.linalg.norm(geom["pos"])
    ghost = _floats(d["ghost"]).reshape(poses.shape)
    jt = walk.joints
    kp = np.abs(jt.t[None, :] - t[:, None]).argmin(axis=1)
    np.testing.assert_allclose(ghost[:, torso, :3], jt.T_world_torso[kp, :3, 3], atol=5.001e-5)
    assert len(d["footprints"]) == len(walk.traj.footprints)
    counts = np.array(d["support_count"])
    assert counts.max() <= d["support_max"] == 24  # the hull of two soles' 12 contact points
    # one or two soles down; none only when the pure-PD servos bounce the robot off the floor
    # at a support exchange (measured 19 of 726 frames)
    assert np.mean(counts >= 4) > 0.95
    assert not d["fell"] and d["fell_text"] == ""


def test_page_is_self_contained_and_small(walk, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    page = replay_page([replay_data(walk)])
    size = len(page.encode())
    assert size <= 450_000, size  # a 14.5-s walk: 400 KB measured (was 1.8 MB: docs/replay.md)
    assert not re.search(r"<(script|link|img)[^>]+(src|href)=", page)  # nothing fetched
    assert three_version() == "three@0.160.0"
    data = page.split('id="naogait-replay-data">', 1)[1].split("</script>", 1)[0]
    assert json.loads(data)[0]["name"] == "double-support"
    licence = Path(__file__).parents[2] / "src/naogait/report/vendor/three/LICENSE"
    assert "MIT" in licence.read_text()


def falling():  # type: ignore[no-untyped-def]
    """The aldebaran gait with 5 mm of sway instead of 38.5: falls at 1.77 s."""
    from naogait.optimize.search import gait_at
    from naogait.pipeline import resolve

    return run(gait_at(resolve("aldebaran").params, ("dy_p",), (5.0,)))


def test_a_fall_is_marked() -> None:
    fallen = falling()
    d = replay_data(fallen)
    assert d["fell"] and d["t_fall"] == pytest.approx(fallen.sim.t_fall)
    assert d["fell_text"].startswith(f"fell at t = {fallen.sim.t_fall:.2f} s, ")


def test_cli_replay_and_bad_paths(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "r.html"
    assert main(["simulate", "elementary", "--replay", str(out)]) == 0
    text = out.read_text()  # three.js inside, compressed (~220 KB)
    assert out.stat().st_size > 200_000 and "naogait-replay-src" in text
    walk = tmp_path / "w.html"
    assert main(["walk", "--velocity", "0.05,0,10", "--duration", "2", "--replay", str(walk)]) == 0
    assert "double-support walk" in walk.read_text()
    capsys.readouterr()
    for bad, why in (
        (tmp_path / "r.png", "must end in .html"),
        (tmp_path / "no" / "r.html", "directory does not exist"),
    ):
        assert main(["simulate", "elementary", "--replay", str(bad)]) == 2
        err = capsys.readouterr().err.strip()
        assert why in err and len(err.splitlines()) == 1


def test_an_engine_walk_replays_with_its_footprints_taken_and_first_planned(
    tmp_path: Path,
) -> None:
    """Frames at 25 Hz of the engine's simulated walk; its footprints are the steps it took,
    at its support exchanges; the planned ones are its core's walked alone (no feedback),
    which for a forward command are the nominal strides (exact)."""
    from naogait.engine.motion import straight
    from naogait.engine.params import EngineParams
    from naogait.engine.run import run_engine
    from naogait.report.replay import engine_replay_data

    r = run_engine(straight(0.1), 4.0, record=True)
    d = engine_replay_data(r, "engine")
    e = r.motion.engines[0]
    assert d["frames"] == 101 and d["ghost"] is None and not d["fell"]
    assert [p["t"] for p in d["footprints"]] == [round(t, 3) for t in e.exchanges]
    planned = d["planned_footprints"]
    assert len(e.steps) >= 6 and len(planned) >= 6  # measured 13 taken (catching), 8 planned
    T = EngineParams().step_time
    assert planned[0]["t"] == pytest.approx(0.5 + 0.4 + T)  # stand, weight shift, a step
    ahead = [p["pos"][0] for p in planned if p["side"] == "left"]
    strides = np.diff(ahead)  # each stride: 2 steps of 0.1 m/s x T
    assert np.abs(strides - 2 * 0.1 * T).max() < 1e-6
    assert main(["walk", "--engine", "--velocity", "0.1,0,0", "--duration", "1",
                 "--replay", str(tmp_path / "e.html")]) == 0  # fmt: skip
    assert "planned_footprints" in (tmp_path / "e.html").read_text()
