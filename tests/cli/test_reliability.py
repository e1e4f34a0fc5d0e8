"""Hostile and careless input: every item of the reliability review, one test each.

Each bad input exits 2 with one line naming the problem, no traceback, and nothing written
(or the previous files intact).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.errors import RecordingError
from naogait.export.recordings import read_recording
from naogait.gait.params import Staged
from naogait.gait.presets import load, preset_path
from naogait.model import constants as c
from naogait.pipeline import prepare, run
from tests.export.recording import write_recording


def _fails(capsys: pytest.CaptureFixture[str], argv: list[str], needle: str) -> str:
    code = main(argv)
    out, err = capsys.readouterr()
    assert code == 2, (code, out, err)
    assert err.count("\n") == 1 and err.startswith("naogait: error: "), err
    assert needle in err, err
    assert "Traceback" not in err
    return err


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


# --- unsafe output ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        (["--arm-swing", "nan"], "'nan' is not a finite number"),
        (["--ip", 'a"); import os; os.system("x'], "must be an IP address or a host name"),
        (["--ip", "nao\nlocal"], "must be an IP address or a host name"),
        (["--record-rate", "nan"], "'nan' is not a finite number"),
        (["--record-rate", "0"], "--record-rate = 0: must be in (0, 200]"),
        (["--record-rate", "-5"], "--record-rate = -5"),
        (["--port", "70000"], "--port = 70000: must be in 1..65535"),
        (["--port", "-1"], "--port = -1"),
    ],
)
def test_export_parameters_are_validated(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, extra: list[str], needle: str
) -> None:
    out = tmp_path / "d"
    _fails(capsys, ["export", "aldebaran", "--naoqi", str(out), "--no-sim-check", *extra], needle)
    assert not out.exists()


def test_script_values_are_literals_not_pasted_text(tmp_path: Path) -> None:
    """A host name reaches the script as a repr() literal: the script compiles and holds it."""
    from naogait.export.naoqi import ScriptParams, recorder_script

    text = recorder_script("qi", ScriptParams("robot-1.lab.example", 9559, 12.5, 3.0))
    assert "DEFAULT_IP = 'robot-1.lab.example'" in text and "DEFAULT_RATE = 12.5" in text
    compile(text, "play.py", "exec")


def test_non_finite_angles_are_never_exported() -> None:
    import dataclasses

    from naogait.errors import UnsafeTrajectoryError
    from naogait.export import safety

    jt = prepare("aldebaran").joints
    q = jt.q.copy()
    q[0, 2] = np.nan  # the initial posture
    bad = dataclasses.replace(jt, q=q)
    problems = safety.check(bad, 4.0)
    assert problems[0].kind == "non-finite" and problems[0].joint == "LShoulderPitch"
    with pytest.raises(UnsafeTrajectoryError, match="not exported even with --force"):
        safety.enforce("x", problems, force=True)


def test_coupled_ik_error_above_tolerance_refuses_export_and_warns(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """dnu_f = 40 deg: the coupled IK leaves the swing foot 29 deg off (tolerance 2 deg)."""
    f = _write(tmp_path / "yaw.toml", 'base = "aldebaran"\ndnu_f = 40\n')
    _fails(
        capsys,
        ["export", str(f), "--naoqi", str(tmp_path / "d"), "--no-sim-check"],
        "coupled IK swing-foot orientation error 29.48 deg",
    )
    assert main(["joints", str(f)]) == 0
    err = capsys.readouterr().err
    assert "warning: the coupled IK misses the swing-foot orientation by up to 29.48 deg" in err


def test_existing_export_directory_needs_force_and_forced_exports_say_so(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    d = tmp_path / "d"
    assert main(["export", "double-support", "--naoqi", str(d)]) == 0
    before = (d / "walk.json").read_bytes()
    capsys.readouterr()
    _fails(capsys, ["export", "optimized", "--naoqi", str(d)], "not empty")
    assert (d / "walk.json").read_bytes() == before
    _fails(capsys, ["export", "double-support", "--naoqi", str(d), "--no-sim-check"], "not empty")
    f = _write(tmp_path / "yaw.toml", 'base = "aldebaran"\ndnu_f = 40\n')
    assert main(["export", str(f), "--naoqi", str(d), "--no-sim-check", "--force"]) == 0
    out, err = capsys.readouterr()
    assert "forced past: coupled IK swing-foot orientation error" in err
    assert "forced past: the simulation check was skipped" in err
    assert "forced past" not in out
    data = json.loads((d / "walk.json").read_text())
    assert len(data["forced_violations"]) == 31  # 30 IK runs and the skipped simulation
    manifest = json.loads((d / "manifest.json").read_text())
    assert manifest["forced"] == data["forced_violations"]
    assert manifest["checks"]["simulated"] is False


# --- tracebacks and exit codes ------------------------------------------------------------


def test_random_bytes_as_gait_file(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    f = tmp_path / "garbage.toml"
    f.write_bytes(np.random.default_rng(0).integers(0, 256, 300, dtype=np.uint8).tobytes())
    for verb in ("gait", "compare"):
        _fails(
            capsys,
            [
                verb,
                str(f),
                *(["--out", str(tmp_path / "r"), "--trials", "0"] * (verb == "compare")),
            ],
            "not UTF-8",
        )
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize("verb", ["analyze", "currents", "identify"])
@pytest.mark.parametrize(
    ("text", "needle"), [("", "is empty"), ("time,LKneePitch\n", "has a header but no data rows")]
)
def test_empty_and_header_only_recordings(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, verb: str, text: str, needle: str
) -> None:
    _fails(capsys, [verb, str(_write(tmp_path / "r.csv", text))], needle)


def test_current_logs_with_one_sample_or_nan(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    one = _write(tmp_path / "one.csv", "time,LKneePitch/ElectricCurrent\n0,0.1\n")
    _fails(capsys, ["currents", str(one)], "has one sample")
    nan = _write(tmp_path / "nan.csv", "time,LKneePitch/ElectricCurrent\n0,nan\n0.01,0.2\n")
    _fails(capsys, ["currents", str(nan), "--json"], "is not finite")


@pytest.mark.parametrize("target", ["dir", "out.txt"])
def test_video_paths_are_checked_before_simulating(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, target: str
) -> None:
    path = tmp_path / target
    if target == "dir":
        path.mkdir()
    start = time.perf_counter()
    _fails(capsys, ["simulate", "aldebaran", "--video", str(path)], "must end in .mp4 or .gif")
    assert time.perf_counter() - start < 1.0  # nothing was simulated


def test_video_without_imageio_exits_2_naming_the_extra(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.setitem(sys.modules, "imageio.v2", None)  # as if not installed
    _fails(capsys, ["simulate", "aldebaran", "--video", str(tmp_path / "w.mp4")], "naogait[video]")


def _children(pid: int) -> list[int]:
    """The process ids whose parent is ``pid`` (from /proc)."""
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(d.name))
    return out


@pytest.mark.slow
@pytest.mark.parametrize(("sig", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_during_optimize_keeps_the_results_and_stops_the_workers(
    tmp_path: Path, sig: int, code: int
) -> None:
    """SIGINT or SIGTERM during a search on two worker processes: one line saying truthfully
    how many walks are kept, exit 130 / 143, and no worker left running."""
    out = tmp_path / "o"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "from naogait.cli.entry import entry; entry()",
            "optimize",
            "--method",
            "nsga2",
            "--batch",
            "8",
            "--budget",
            "400",
            "--out",
            str(out),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=dict(os.environ, PYTHONUNBUFFERED="1"),
        # as from a terminal: a child inherits an *ignored* SIGINT (Python then never raises
        # KeyboardInterrupt), and a test worker may have it ignored (a library an earlier test
        # ran there can leave it so; seen in the slow suite): give the child the default
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    deadline = time.time() + 120
    while time.time() < deadline and not (
        (out / "results.jsonl").exists() and (out / "results.jsonl").read_text().count("\n") >= 8
    ):  # in the search's steady state (a batch written), not during start-up
        time.sleep(0.2)
    workers = _children(proc.pid)
    assert workers  # the local backend's worker processes
    t = time.time()
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    assert time.time() - t < 10.0  # stopped at once, not after the running batch
    assert proc.returncode == code
    lines = err.strip().splitlines()
    assert "Traceback" not in err
    kept = (out / "results.jsonl").read_text().count("\n")
    assert lines[-1] == (
        f"naogait: error: interrupted; {kept} simulated walks kept in {out / 'results.jsonl'} "
        "(run again with the same options to resume)"
    )
    time.sleep(0.5)
    for pid in workers:  # no orphan left running (a zombie waiting for init is dead)
        try:
            state = (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue  # gone
        assert state == "Z", (pid, state)


def _evaluation(objective: float, right: float, left: float) -> object:
    from naogait.optimize.measure import Metrics
    from naogait.optimize.objective import Evaluation

    m = Metrics(right, left, 0.07, 0.5, 30.0, False, -1.0, 0.0, True)
    return Evaluation(objective, False, m)


def test_truncated_or_foreign_results_file_keeps_the_good_lines(tmp_path: Path) -> None:
    """A cut last line is set aside (results.jsonl.partial), not glued to the next record; a
    foreign line is skipped; a second writer is refused while the file is open."""
    from naogait.errors import ResultsFileError
    from naogait.optimize.search import ResultsFile

    f = tmp_path / "results.jsonl"
    with ResultsFile(f, ("dy_p",), "ctx") as store:
        store.add([40.0], _evaluation(42.0, 41.0, 43.0))
        with pytest.raises(ResultsFileError, match="another naogait run is writing it"):
            ResultsFile(f, ("dy_p",), "ctx")
    cut = '{"names": ["dy_p"], "context": "ctx", "x": [41.0], "obj'
    with f.open("a") as fh:
        fh.write('{"hello": 1}\n' + cut)
    with ResultsFile(f, ("dy_p",), "ctx") as again:
        assert again.skipped == 1 and list(again.cache) == [(40.0,)]
        assert again.file is not None and again.file.repaired == cut
        again.add([42.0], _evaluation(40.0, 39.0, 41.0))
    assert (tmp_path / "results.jsonl.partial").read_text() == cut + "\n"
    lines = f.read_text().splitlines()
    assert len(lines) == 3 and json.loads(lines[-1])["x"] == [42.0]  # a line of its own
    with ResultsFile(f, ("dy_p",), "ctx") as third:
        assert sorted(third.cache) == [(40.0,), (42.0,)]


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ('base = "aldebaran"\nns = 1000000000\n', "naogait walks at most 1000 steps"),
        ('base = "aldebaran"\nT_after = 1e9\n', "naogait walks at most 900"),
    ],
)
def test_problem_size_is_bounded_up_front(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, text: str, needle: str
) -> None:
    _fails(capsys, ["gait", str(_write(tmp_path / "g.toml", text))], needle)


def test_sampling_rate_is_bounded(capsys: pytest.CaptureFixture[str]) -> None:
    _fails(capsys, ["joints", "aldebaran", "--rate", "1e6"], "must be at most 1000 Hz")


def test_a_fifo_or_device_is_not_read(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    fifo = tmp_path / "g.toml"
    os.mkfifo(fifo)
    _fails(capsys, ["gait", str(fifo)], "is not a regular file")
    _fails(capsys, ["gait", "/dev/null"], "is not a regular file")


def test_json_into_a_closed_pipe_is_quiet() -> None:
    entry = "from naogait.cli.entry import entry; entry()"
    cmd = f"{sys.executable} -c '{entry}' gait aldebaran --json | head -1"
    res = subprocess.run(cmd, shell=True, capture_output=True, text=True, timeout=120)
    assert res.stdout == "{\n" and res.stderr == ""


# --- confident nonsense -------------------------------------------------------------------


def test_incomplete_gait_files_are_errors(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    _fails(capsys, ["gait", str(_write(tmp_path / "e.toml", ""))], "misses the parameter(s) ns, T1")
    lines = preset_path("aldebaran").read_text().splitlines()
    no_dx = "\n".join(line for line in lines if not line.startswith("dx_p"))
    _fails(
        capsys, ["gait", str(_write(tmp_path / "n.toml", no_dx))], "misses the parameter(s) dx_p"
    )
    assert main(["gait", str(_write(tmp_path / "b.toml", 'base = "aldebaran"\ndx_p = 30\n'))]) == 0


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("dx_p = -38.5", "dx_p = -38.5 mm: must be >= 0"),
        ("dlambda_p = 50", "dlambda_p = 50 deg: must be within +-45 deg"),
        ("dlambda_p = 30", "dlambda_p = 30 deg: the left leg would need"),
        ("z_pini = 400", "z_pini = 400 mm: the left leg would need"),
        ("y_fini = 40", "y_fini = 40 mm: must be >= 45 mm"),
        ('units = "si"\nz_pini = 0.4', "z_pini = 0.4 m:"),
    ],
)
def test_errors_speak_the_files_units_and_name_the_changed_parameter(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, text: str, needle: str
) -> None:
    err = _fails(
        capsys, ["gait", str(_write(tmp_path / "g.toml", f'base = "aldebaran"\n{text}\n'))], needle
    )
    assert "np.float64" not in err


def test_recordings_are_validated_once(tmp_path: Path) -> None:
    joints = _write(tmp_path / "j.csv", "time,LKneePitch\n0,0.5\n0.01,0.5\n")
    with pytest.raises(RecordingError, match="no ElectricCurrent column"):
        read_recording(joints).require("currents")
    ms = _write(tmp_path / "ms.csv", "time,LKneePitch/ElectricCurrent\n0,0.1\n10,0.1\n20,0.1\n")
    with pytest.raises(RecordingError, match="time must be in seconds"):
        read_recording(ms)
    back = _write(
        tmp_path / "b.csv", "time,LKneePitch/ElectricCurrent\n0,0.1\n0.02,0.1\n0.01,0.1\n"
    )
    with pytest.raises(RecordingError, match="time does not increase"):
        read_recording(back)
    fsr = ",".join(["time", *c.FSR_KEYS])
    zero = _write(tmp_path / "z.csv", fsr + "\n0" + ",0" * 8 + "\n0.01" + ",0" * 8 + "\n")
    with pytest.raises(RecordingError, match="FSRs read no load"):
        read_recording(zero).require("fsr")
    huge = _write(tmp_path / "h.csv", fsr + "\n0" + ",1e300" * 8 + "\n0.01" + ",1" * 8 + "\n")
    with pytest.raises(RecordingError, match="outside"):
        read_recording(huge)
    angles = _write(tmp_path / "a.csv", "time,LKneePitch\n0,12\n0.01,0.5\n")
    with pytest.raises(RecordingError, match="is not LKneePitch's angle in rad"):
        read_recording(angles)


def test_the_exported_scripts_recording_feeds_every_recording_verb(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """recording.csv as the exported script writes it (ALMemory keys, %.6f) is read by analyze,
    currents and identify."""
    g = run(prepare(load("aldebaran").params.replace(ns=7)))
    rec = write_recording(tmp_path / "recording.csv", g.sim)
    assert main(["analyze", str(rec), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["steps"] >= 6
    assert main(["currents", str(rec), "--json"]) == 0
    assert len(json.loads(capsys.readouterr().out)["joints"]) == 12
    assert main(["identify", str(rec), "-o", str(tmp_path / "id.toml"), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["steps"] == 7  # the simulated walk's 7 steps
    assert (tmp_path / "id.toml").exists()


def test_stand_says_when_the_robot_fell(capsys: pytest.CaptureFixture[str]) -> None:
    assert (
        main(
            [
                "stand",
                "--posture",
                "zero",
                "--set",
                "LHipPitch=-1.2",
                "--set",
                "RHipPitch=-1.2",
                "--duration",
                "2",
            ]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert out.startswith("FELL after") and "stood" not in out


def test_optimize_refuses_duplicate_params_and_de_options_with_the_paraboloid(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    o = str(tmp_path / "o")
    _fails(capsys, ["optimize", "--params", "dy_p,dy_p", "--out", o], "is given more than once")
    _fails(capsys, ["optimize", "--budget", "10", "--out", o], "--budget is for --method de")
    _fails(capsys, ["optimize", "--bounds", "1:2,3:4", "--out", o], "--bounds is for --method de")


def test_optimize_refuses_when_every_point_falls(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    import naogait.optimize.thesis_method as tm
    from naogait.optimize.measure import failed
    from naogait.optimize.objective import Evaluation

    def all_fall(gaits: list[object], *args: object, **kw: object) -> list[Evaluation]:
        return [Evaluation(1000.0, True, failed("fell")) for _ in gaits]

    monkeypatch.setattr(tm, "score", all_fall)
    o = tmp_path / "o"
    _fails(capsys, ["optimize", "--out", str(o)], "every evaluated gait fell")
    assert not (o / "best.toml").exists()


def test_paraboloid_writes_the_better_of_the_fit_and_the_best_evaluated_point(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    import naogait.cli.optimize_cmd as cmd
    from naogait.optimize.paraboloid import ParaboloidFit
    from naogait.optimize.thesis_method import TABLE_7_2_POINTS, ThesisOptimisation

    base = load("double-support").params
    gaits = tuple(base.replace(dz_f=Staged.of(0.02 + 0.001 * k)) for k in range(7))
    evals = tuple(_evaluation(40.0 - (k == 3) * 4.18, 40.0, 40.0) for k in range(7))

    def fake(*args: object, **kwargs: object) -> ThesisOptimisation:
        return ThesisOptimisation(
            ("dy_p", "dz_f"),
            TABLE_7_2_POINTS,
            gaits,
            evals,
            ParaboloidFit((1.0, 41.0, 23.0), 1.0),
            base,
            _evaluation(38.77, 38.0, 39.5),
        )

    monkeypatch.setattr(cmd, "thesis_optimisation", fake)
    assert main(["optimize", "--out", str(tmp_path), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["fitted_optimum_loss"] == 38.77
    assert info["best_evaluated_loss"] == pytest.approx(35.82)
    assert info["written"] == "best evaluated point"
    written = load(str(tmp_path / "best.toml")).params
    assert written.dz_f.cruise == pytest.approx(0.023, abs=1e-12)  # the fourth evaluated point


def test_compare_ranks_falls_last_and_matches_the_thesis_on_parameters() -> None:
    from naogait.report.compare import ordering, thesis_figures

    rows = [
        {
            "gait": "fell",
            "fell": True,
            "t_fall_s": 1.0,
            "delta_w_sim_R_mm": 20.0,
            "delta_w_sim_L_mm": 20.0,
        },
        {
            "gait": "walked",
            "fell": False,
            "t_fall_s": None,
            "delta_w_sim_R_mm": 45.0,
            "delta_w_sim_L_mm": 45.0,
        },
    ]
    assert ordering(rows, "delta_w_sim") == ["fell", "walked"]  # least stable first
    ald = load("aldebaran").params
    assert thesis_figures(ald) == ("aldebaran", (44.315462, 43.408217))
    assert thesis_figures(ald.replace(z_pini=0.27)) is None  # an edited "aldebaran"
