"""The engine under pushes and trials: a pushed world's walk does not depend on the worlds
beside it (the IK solves every world on its own), the verbs' engine options, and (slow) the
benchmark and the report end to end. Tolerances: exact (worlds); bounds > 0."""

from __future__ import annotations

import json
import math
from dataclasses import asdict
from types import SimpleNamespace

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.engine import pushes
from naogait.engine.core import WalkEngine
from naogait.engine.motion import straight
from naogait.engine.params import EngineParams
from naogait.engine.run import engine_model, engine_walk
from naogait.sim.config import SimConfig
from naogait.sim.controls import add_push


def test_a_pushed_world_does_not_depend_on_its_neighbours() -> None:
    cfg = SimConfig()
    sim = engine_model(cfg)
    n_settle, span = round(cfg.settle / cfg.timestep), 3.0
    n = n_settle + round(span / cfg.timestep) + 1

    def push(impulse: float, angle: float) -> np.ndarray:
        e = np.zeros((n, sim.mj.nu))
        k = n_settle + round(1.8 / cfg.timestep)
        xy = (impulse * math.cos(angle), impulse * math.sin(angle))
        add_push(e, sim, k, xy, 0.1, cfg.timestep)
        return e

    a, b, c = push(3.0, math.pi / 2), push(6.0, 0.0), push(1.0, -math.pi / 2)
    (alone,) = engine_walk(straight(0.1), span, cfg=cfg, extra=a[None], sim=sim)
    beside = engine_walk(straight(0.1), span, cfg=cfg, worlds=3, extra=np.stack([b, a, c]), sim=sim)
    assert beside[1].final_pose == alone.final_pose and beside[1].fell == alone.fell


@pytest.mark.parametrize(("vy", "key"), [(0.0, "step_time"), (0.08, "side_step_time")])
def test_the_bounds_model_the_steps_the_walk_takes(
    vy: float, key: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The capturability bounds of a walk take the time of its steps: ``side_step_time`` for
    a sideways command (exact)."""
    limits = {"forward": 0.08, "backward": 0.04, "separation": 0.155, "turn": 0.3}
    e = WalkEngine(asdict(EngineParams()), limits, (0.0207, 0.0057), (0.0113, 0.0, -0.0512))
    e.command(0.0, vy, 0.0)
    feet = {"left": [0.0, 0.06, 0.0], "right": [0.0, -0.06, 0.0]}
    st = {"time": 0.0, "stance": "right", "feet": feet, "xi": [0.0, 0.0], "left": 0.2}
    times: list[float] = []
    real = pushes.Pendulum

    def pendulum(mass: float, z_com: float, step_time: float) -> object:
        times.append(step_time)
        return real(mass, z_com, step_time)

    monkeypatch.setattr(pushes, "Pendulum", pendulum)
    m = SimpleNamespace(states=[{**st, "exchange": True}], engines=[e])
    b = pushes._bounds(m, 0.0, {"left": math.pi / 2}, "measured", 5.3)  # type: ignore[arg-type]
    assert times == [e.p[key]] and b["left"]["N"] > 0.0


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["robustness"], "give a GAIT"),
        (["robustness", "aldebaran", "--engine"], "not both"),
        (["pushes", "ds", "--velocity", "0.1,0,0"], "go with --engine"),
        (["pushes", "--engine", "--velocity", "0,0,0"], "does not walk"),
        (["robustness", "--engine", "--closed-loop"], "closes its own loop"),
        (["robustness", "--engine", "--trials", "0"], "--trials"),
    ],
)
def test_engine_options_fail_in_one_line(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1


@pytest.mark.slow
def test_walk_to_a_pose(capsys: pytest.CaptureFixture[str]) -> None:
    """walk --engine --to: it gets there (5 cm: the engine's odometry is its own footsteps,
    not the floor; measured 2 cm off, docs/engine.md) and stops."""
    assert main(["walk", "--engine", "--to", "0.3,0,0", "--json"]) == 0
    w = json.loads(capsys.readouterr().out)
    assert not w["fell"] and "stop" in w["modes"] and w["goal"]["x_m"] == 0.3
    assert abs(w["final_pose"]["x_m"] - 0.3) < 0.05 and abs(w["final_pose"]["y_m"]) < 0.05


@pytest.mark.slow
def test_push_benchmark_and_report_of_the_engine(
    tmp_path: pytest.TempPathFactory, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["pushes", "--engine", "--phases", "single_support", "--directions", "left"]
    assert main([*argv, "--json"]) == 0
    b = json.loads(capsys.readouterr().out)
    assert b["run"] == "engine" and b["limits_Ns"]["left"]["single_support"] > 0.5
    assert b["bounds_Ns"]["left"]["single_support"]["N"] > 0.0
    assert main(["robustness", "--engine", "--trials", "2", "--no-pushes", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["run"] == "engine" and r["trials"] == 2 and 0.0 <= r["survival_rate"] <= 1.0
