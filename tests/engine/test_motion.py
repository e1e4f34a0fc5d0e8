"""The engine on the simulated robot: it walks, its targets stay in the joint ranges, its
worlds do not depend on each other, and the verb. Tolerances: exact (worlds), speeds to the
figures measured in docs/engine.md within a third."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.engine.motion import EngineMotion, straight
from naogait.engine.run import engine_walk, load_commands
from naogait.errors import ParameterError
from naogait.model import constants as c
from naogait.sim.motion import Sensors


def test_it_walks_forward_without_falling() -> None:
    (w,) = engine_walk(straight(0.2), 5.0)
    assert not w.fell and w.final_pose[0] > 0.2 and w.velocity[0] > 0.06  # measured 0.77, 0.21
    assert abs(w.final_pose[1]) < 0.1 and "walk" in w.modes
    # per command, the steps it took to be walked: standing held without one, 0.2 m/s
    # walked (within 0.04 m/s) after the start's weight shift and 2-3 strides (measured 4)
    stand, go = w.response
    assert stand.steps == 0 and 1 <= go.steps <= 6
    assert abs(go.reached[0] - 0.2) <= 0.04 and not math.isnan(go.reached[1])


def test_worlds_are_independent() -> None:
    a = engine_walk(straight(0.15), 2.0, worlds=1)[0]
    b = engine_walk(straight(0.15), 2.0, worlds=3)
    assert all(x.final_pose == a.final_pose for x in b)


def test_targets_stay_in_the_joint_ranges() -> None:
    m = EngineMotion(straight(0.3, 0.1, 1.0), 3.0)
    m.reset(2, 0.002, 5)
    q = np.tile(m.q0, (2, 1))
    s = Sensors(q, np.zeros((2, 3)), np.zeros((2, 2)), np.zeros((2, 3)), np.full((2, 8), 5.0))
    for k in range(200):
        tg = m.tick(s, np.full(2, k * 0.01))
        assert (tg.q >= c.LOWER - 1e-12).all() and (tg.q <= c.UPPER + 1e-12).all()
        assert np.isfinite(tg.q).all()


def test_gyro_damping_turns_the_support_ankle_against_the_body() -> None:
    """A forward pitch rate (+gyro y) and a roll to the right (+gyro x) raise the support
    leg's AnklePitch, AnkleRoll and HipRoll by gain x the filtered rate (1e-12 rad)."""
    m = EngineMotion(straight(0.0), 1.0)
    m.reset(1, 0.002, 5)
    q0 = np.tile(m.q0, (1, 1))
    out = {"support": "left", "mode": "walk"}
    meas = [0.0] * 7 + [0.4, 1.0]
    q = np.array([m.robots[0].finish(out, m.q0.tolist(), meas)])
    p, j = m.params, c.JOINT_INDEX
    assert q[0, j["LAnklePitch"]] - q0[0, j["LAnklePitch"]] == pytest.approx(0.5 * p.gyro_pitch)
    assert q[0, j["LAnkleRoll"]] - q0[0, j["LAnkleRoll"]] == pytest.approx(0.2 * p.gyro_roll)
    assert q[0, j["LHipRoll"]] - q0[0, j["LHipRoll"]] == pytest.approx(0.2 * p.gyro_hip_roll)
    assert (
        q[0, [j["RAnklePitch"], j["RAnkleRoll"]]] == q0[0, [j["RAnklePitch"], j["RAnkleRoll"]]]
    ).all()


def test_readings_that_are_not_finite_give_finite_targets() -> None:
    """A world whose sensors read NaN (a robot tumbling out of range) measured nothing; its
    targets and the other world's stay finite and within the ranges."""
    m = EngineMotion(straight(0.2), 1.0)
    m.reset(2, 0.002, 5)
    q = np.tile(m.q0, (2, 1))
    gyro = np.array([[0.0, 0.0, 0.0], [np.nan, np.nan, 0.0]])
    s = Sensors(q, gyro, np.zeros((2, 2)), np.zeros((2, 3)), np.full((2, 8), 5.0))
    for k in range(80):
        tg = m.tick(s, np.full(2, k * 0.01))
        assert np.isfinite(tg.q).all() and (tg.q >= c.LOWER - 1e-12).all()


def test_command_files(tmp_path: Path) -> None:
    f = tmp_path / "c.toml"
    f.write_text("[[command]]\nt = 1.0\nvx = 0.1\n[[command]]\nt = 0.0\nturn_deg = 10\n")
    cmds = load_commands(f)
    assert cmds[0] == (0.0, 0.0, 0.0, math.radians(10)) and cmds[1][1] == 0.1
    f.write_text("[[command]]\nt = 1.0\nspeed = 0.1\n")
    with pytest.raises(ParameterError, match="unknown key"):
        load_commands(f)


def test_the_verb(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["walk", "--engine", "--velocity", "0.1,0,0", "--duration", "2", "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["fell"] is False and info["steps"] >= 3  # 0.36-s steps after a 0.9-s start
    # per command the steps it took: standing held without one (a 2-s walk may not reach 0.1)
    assert info["commands"][0]["steps_to_reach"] == 0 and len(info["commands"]) == 2
    assert main(["walk", "--engine", "--velocity", "0.1,0,0", "--duration", "4"]) == 0
    text = capsys.readouterr().out
    assert "held without a step" in text and ("walked after" in text or "not reached" in text)
    assert main(["walk", "--engine", "--suite"]) == 2
    assert main(["walk", "--engine", "--velocity", "0.1,0,0", "--duration", "1e9"]) == 2
    assert "duration" in capsys.readouterr().err


def test_it_stops_and_stands_after_a_fast_walk() -> None:
    """Stopped from 0.2 m/s (reached: 0.198), the engine steps until both feet can stop it,
    closes its feet and stands without falling (with the standing bias learnt over 0.1 s it
    fell forward 2 s after it stood; stopping on the first closed feet, still at 0.1 m/s, it
    fell forward 1.4 s after). (From 0.25 m/s, which it now walks at 0.22-0.25, this walk falls
    0.5 s after the stop: docs/engine.md.)"""
    from naogait.engine.export_checks import export_commands

    (w,) = engine_walk(export_commands(straight(0.2), 6.0), 11.0, robot_ik=True)
    assert not w.fell and w.modes[-1] == "stop" and w.velocity[0] < 0.02  # measured ~0
