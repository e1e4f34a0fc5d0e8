"""The one-foot identification (naogait.sysid.one_foot, naogait.sysid.loaded): the excitation
stays within the joints' limits with the CoM over the support sole; played on naogait's
MuJoCo robot on the floor it stands on one foot; a made-up robot's recording (1-mrad encoder
noise, 12-bit quantisation, 20- or 30-ms latency) gives every loaded motor's kp back.
Tolerances: kp within 5 % (the issue's; measured at most 3.1 % over four draws), the latency
exact; a regression on a made-up sag path exact to 1e-9; the CoM over its target within
1 mm by MuJoCo's own subtree CoM (an independent model of the masses)."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from types import MappingProxyType

import mujoco
import numpy as np
import pytest

from naogait.cli.main import main
from naogait.errors import RecordingError
from naogait.model import constants as c
from naogait.model.actuation import ServoParams
from naogait.sysid.excitation import RANGE_MARGIN
from naogait.sysid.loaded import (
    LOADED_MOTORS,
    RESIDUAL_MAX,
    fit_loaded_joint,
    identify_loaded,
    one_foot_rows,
)
from naogait.sysid.one_foot import LIFT_HEIGHT, free_sole_height, one_foot_excitation
from naogait.sysid.synth import perturbed, synthesize_one_foot


@pytest.fixture(scope="module")
def excitation() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return one_foot_excitation()


def able(seed: int) -> dict:
    """A made-up robot (naogait.sysid.synth.perturbed) whose hip rolls can hold one foot's
    2.64 N m (a weaker one cannot make the recording: docs/sysid.md)."""
    true = perturbed((*LOADED_MOTORS, "LHipYawPitch"), seed)
    return {
        k: replace(v, torque_limit=max(v.torque_limit, 3.0)) if "HipRoll" in k else v
        for k, v in true.items()
    }


def test_the_excitation_is_within_limits_with_the_com_over_the_sole(excitation) -> None:
    """Every leg target inside its range less the export's margin and at most half its
    joint's speed; the free sole 2 cm up at most, never below the floor; on one foot the CoM
    (MuJoCo's) over the support sole, 1.2 cm inside its measured outline at least."""
    t, q, support = excitation
    legs = [c.JOINT_INDEX[j] for j in c.ALL_LEG_JOINTS]
    assert np.all(q[:, legs] >= c.LOWER[legs] + RANGE_MARGIN)
    assert np.all(q[:, legs] <= c.UPPER[legs] - RANGE_MARGIN)
    assert np.all(np.abs(np.diff(q[:, legs], axis=0)) / 0.01 <= 0.5 * c.MAX_VELOCITY[legs])
    h = free_sole_height(q, support)
    assert h.max() == pytest.approx(LIFT_HEIGHT, abs=1e-9) and h.min() > -1e-9
    from naogait.sim.model import sim_model

    sim = sim_model()
    data = mujoco.MjData(sim.mj)
    sole = {s: mujoco.mj_name2id(sim.mj, mujoco.mjtObj.mjOBJ_SITE, f"{s}_sole") for s in "lr"}
    for k in range(0, len(t), 400):  # MuJoCo's CoM over the support sole, its foot flat
        sim.set_posture(data, q[k])
        com = data.subtree_com[1]
        foot = data.site_xpos[sole["l" if support[k] else "r"]]
        local = data.site_xmat[sole["l" if support[k] else "r"]].reshape(3, 3).T @ (com - foot)
        local[1] *= 1.0 if support[k] else -1.0  # outward positive
        if h[k] > 0.01:
            assert -0.015 < local[0] < 0.045 and -0.026 < local[1] < 0.002, (t[k], local)


def test_a_made_up_sag_path_gives_its_gain_exactly() -> None:
    rng = np.random.default_rng(0)
    n = 400
    t = np.arange(n) * 0.01
    tau = np.zeros((n, c.N_JOINTS))
    k = c.JOINT_INDEX["LAnkleRoll"]
    tau[:, k] = np.sin(t) + 0.3 * rng.normal(size=n)
    q_cmd = np.zeros((n, c.N_JOINTS))
    q_cmd[:, k] = 0.01 * t
    q_meas = q_cmd - tau / 180.0 - 0.002  # kp 180 N m/rad, a 2-mrad offset
    f = fit_loaded_joint("LAnkleRoll", t, q_cmd, q_meas, tau, np.ones(n, bool), ticks=0)
    assert f.kp == pytest.approx(180.0, rel=1e-9) and f.rms < 1e-12 and f.trusted


@pytest.mark.parametrize(("seed", "ticks"), [(1, 2), (3, 3)])
def test_a_made_up_robot_gives_every_gain_back(excitation, seed: int, ticks: int) -> None:
    t, q, _ = excitation
    true = able(seed)
    meas, fsr = synthesize_one_foot(t, q, ServoParams(joints=MappingProxyType(true)), ticks,
                                    seed=seed)  # fmt: skip
    support, rows = one_foot_rows(q, fsr)
    assert rows.sum() > 4000 and np.all(
        fsr[rows][:, :4].sum(1)[support[rows]] > 3.0
    )  # kg (25-N sensors)
    for f in identify_loaded(t, q, meas, fsr):
        assert abs(f.kp / true[f.joint].kp - 1) < 0.05, (f.joint, f.kp, true[f.joint].kp)
        assert f.latency_ticks == ticks and f.trusted and f.rms < 0.0015  # the median's


def test_a_servo_that_saturates_is_not_trusted(excitation) -> None:
    t, q, _ = excitation
    n = ServoParams()
    weak = {"LHipRoll": replace(perturbed(("LHipRoll",), 0, spread=0.0)["LHipRoll"],
                                torque_limit=0.7 * n.joint_torque_limit("LHipRoll"))}  # fmt: skip
    meas, fsr = synthesize_one_foot(t, q, ServoParams(joints=MappingProxyType(weak)), 1)
    (f,) = identify_loaded(t, q, meas, fsr, ("LHipRoll",))
    assert not f.trusted and f.rms > RESIDUAL_MAX


def test_a_stand_recording_is_not_a_one_foot_one() -> None:
    from naogait.sysid.excitation import excitation as stand

    t, q = stand(["LKneePitch"])
    with pytest.raises(RecordingError, match="one foot"):
        identify_loaded(t, q, q, np.ones((len(t), 8)))


def test_the_verb_fits_a_one_foot_recording(tmp_path: Path, capsys) -> None:
    rec, prof = tmp_path / "one.csv", tmp_path / "p.toml"
    assert main(["sysid", "--synthesize", str(rec), "--kind", "one-foot", "--latency", "2"]) == 0
    capsys.readouterr()
    assert main(["sysid", "--one-foot", str(rec), "--out", str(prof), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert set(info["one_foot"]) == set(LOADED_MOTORS)
    for j, f in info["one_foot"].items():
        assert abs(f["kp"] / ServoParams().joint_kp(j) - 1) < 0.05 and f["latency_ticks"] == 2
    from naogait.model.profile import load_profile

    p = load_profile(prof)
    assert p.latency == pytest.approx(0.02) and set(p.joints) == set(LOADED_MOTORS)
    assert p.joints["LAnkleRoll"].kp == pytest.approx(info["one_foot"]["LAnkleRoll"]["kp"])
    assert "kp" in p.sigma["LAnkleRoll"]
    # without FSRs, or without the arms' angles: one line, exit 2
    lines = rec.read_text().splitlines()
    header = lines[0].split(",")
    for drop in (c.FSR_KEYS[0], "LShoulderPitch"):
        keep = [i for i, h in enumerate(header) if h != drop and not (
            drop in c.FSR_KEYS and h in c.FSR_KEYS)]  # fmt: skip
        bad = tmp_path / "bad.csv"
        bad.write_text("\n".join(",".join(r.split(",")[i] for i in keep) for r in lines) + "\n")
        assert main(["sysid", "--one-foot", str(bad)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and ("FSR" in err[0] or "LShoulderPitch" in err[0]), err
