"""Fuzz over the CLI: every verb that reads a file gets random bytes, empty files, NaN, inf
and huge values, and truncated files. Each run exits 0 with finite outputs or exits 2 with one
line on stderr, never a traceback, never a non-finite number in an output file.

The default suite runs a seeded sample of the cases; the slow suite runs them all."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.gait.presets import load, preset_path
from naogait.pipeline import prepare, run
from tests.export.recording import write_recording

Case = tuple[str, Callable[[Path], Path]]


def _bytes(n: int, seed: int) -> Callable[[Path], Path]:
    def make(d: Path) -> Path:
        f = d / "in.toml"
        f.write_bytes(np.random.default_rng(seed).integers(0, 256, n, dtype=np.uint8).tobytes())
        return f

    return make


def _text(name: str, text: str) -> Callable[[Path], Path]:
    def make(d: Path) -> Path:
        f = d / name
        f.write_text(text)
        return f

    return make


PRESET = preset_path("double-support").read_text()
_KEYS = [line.split("=")[0].strip() for line in PRESET.splitlines() if "=" in line]
_NUMERIC = [k for k in _KEYS if k not in ("name", "description", "source", "units", "first_swing")]


def _gait_cases() -> list[Case]:
    cases: list[Case] = [
        ("empty", _text("e.toml", "")),
        ("bytes-64", _bytes(64, 1)),
        ("bytes-4k", _bytes(4096, 2)),
        ("utf8-junk", _text("j.toml", "é✓ = ∞\n[[[")),
    ]
    for value in ("nan", "inf", "-inf", "1e300", "-1e300", "1e20", '"text"', "[1, 2]", "true"):
        for key in _NUMERIC[:: max(1, len(_NUMERIC) // 6)]:
            cases.append(
                (f"{key}={value}", _text("v.toml", f'base = "double-support"\n{key} = {value}\n'))
            )
    for cut in (0.1, 0.33, 0.5, 0.77, 0.99):
        cases.append((f"truncated-{cut}", _text("t.toml", PRESET[: int(len(PRESET) * cut)])))
    cases.append(
        (
            "plan-nan",
            _text(
                "p.toml",
                'base = "aldebaran"\n[[steps]]\nside = "left"\n'
                "x = nan\ny = 50\nyaw = 0\nduration = 0.5\n"
                "double_support = 0\nlift = 20\n",
            ),
        )
    )
    return cases


@pytest.fixture(scope="module")
def recording_text(tmp_path_factory: pytest.TempPathFactory) -> str:
    g = run(prepare(load("aldebaran").params.replace(ns=4)))
    return write_recording(tmp_path_factory.mktemp("rec") / "r.csv", g.sim).read_text()


def _csv_cases(rec: str) -> list[Case]:
    header, *rows = rec.splitlines()
    cases: list[Case] = [
        ("empty", _text("r.csv", "")),
        ("bytes", _bytes(2048, 3)),
        ("header", _text("r.csv", header + "\n")),
    ]
    for cut in (0.05, 0.5, 0.93):
        cases.append((f"truncated-{cut}", _text("r.csv", rec[: int(len(rec) * cut)])))
    for value in ("nan", "inf", "1e300", "-1e300", "abc"):
        bad = [header, *rows[:20]]
        k = 7
        cols = bad[k].split(",")
        cols[3] = value
        bad[k] = ",".join(cols)
        cases.append((f"cell={value}", _text("r.csv", "\n".join(bad) + "\n")))
    return cases


VERBS: dict[str, Callable[[Path, Path], list[str]]] = {
    "gait": lambda f, d: ["gait", str(f), "--json", "--toml", str(d / "o.toml")],
    "joints": lambda f, d: ["joints", str(f), "--json", "--csv", str(d / "o.csv")],
    "zmp": lambda f, d: ["zmp", str(f), "--json"],
    "simulate": lambda f, d: ["simulate", str(f), "--json", "--out", str(d / "sim")],
    "export": lambda f, d: ["export", str(f), "--naoqi", str(d / "x"), "--no-sim-check"],
    "compare": lambda f, d: ["compare", str(f), "--out", str(d / "rep"), "--json", "--trials", "0"],
    "sim-config": lambda f, d: ["simulate", "aldebaran", "--sim-config", str(f), "--json"],
}
CSV_VERBS: dict[str, Callable[[Path, Path], list[str]]] = {
    "analyze": lambda f, d: ["analyze", str(f), "--json"],
    "currents": lambda f, d: ["currents", str(f), "--json"],
    "identify": lambda f, d: ["identify", str(f), "-o", str(d / "id.toml"), "--json"],
}


def _finite_text(text: str) -> bool:
    low = text.lower()
    return "nan" not in low.replace("name", "").replace("nao", "") and "infinity" not in low


def _check(argv: list[str], out_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(argv)
    out, err = capsys.readouterr()
    assert code in (0, 2), (argv, code, err)
    assert "Traceback" not in err
    if code == 2:
        assert err.count("\n") == 1 and err.startswith("naogait: error: "), err
        return
    if argv[-1] == "--json" or "--json" in argv:
        json.loads(out, parse_constant=lambda c: pytest.fail(f"non-finite {c} in {argv}"))
    for f in out_dir.rglob("*"):  # output files only (the input is the case itself)
        if f.name in ("in.toml", "e.toml", "j.toml", "v.toml", "t.toml", "p.toml", "r.csv"):
            continue
        if f.is_file() and f.suffix in (".json", ".toml", ".csv"):
            assert _finite_text(f.read_text()), f


def _run_cases(
    cases: list[Case],
    verbs: dict[str, Callable[[Path, Path], list[str]]],
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    every: int,
) -> None:
    k = 0
    for _name, make in cases:
        for verb, argv in verbs.items():
            k += 1
            if k % every:
                continue
            d = tmp_path / f"{verb}-{k}"
            d.mkdir(parents=True)
            _check(argv(make(d), d), d, capsys)


@pytest.mark.parametrize("every", [3])
def test_gait_files_sample(capsys: pytest.CaptureFixture[str], tmp_path: Path, every: int) -> None:
    _run_cases(_gait_cases(), VERBS, tmp_path, capsys, every)


def test_recordings_sample(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, recording_text: str
) -> None:
    _run_cases(_csv_cases(recording_text), CSV_VERBS, tmp_path, capsys, 2)


@pytest.mark.slow
def test_every_case(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, recording_text: str
) -> None:
    _run_cases(_gait_cases(), VERBS, tmp_path / "g", capsys, 1)
    _run_cases(_csv_cases(recording_text), CSV_VERBS, tmp_path / "r", capsys, 1)
