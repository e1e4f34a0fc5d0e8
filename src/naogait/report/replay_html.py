"""The interactive 3D replay as HTML: one viewer for one or more walks, self-contained.

three.js (vendored from npm, MIT, ``report/vendor/three``; docs/replay.md says why) and the
viewer (``report/replay_app.js``) are inlined as ``data:`` modules of an import map, and the
walks (:func:`naogait.report.replay.replay_data`) as a JSON block, so the page needs no
network and works from disk. :func:`replay_section` is the part the report embeds;
:func:`replay_page` a standalone file (``simulate --replay``, ``walk --replay``).
"""

from __future__ import annotations

import base64
import html
import json
from importlib import resources
from typing import Any

_VENDOR = "report/vendor/three"


def _asset(path: str) -> str:
    return resources.files("naogait").joinpath(path).read_text(encoding="utf-8")


def _module(text: str) -> str:
    return "data:text/javascript;base64," + base64.b64encode(text.encode()).decode()


def three_version() -> str:
    """The vendored three.js release (e.g. ``three@0.160.0``)."""
    return _asset(f"{_VENDOR}/VERSION").split()[0]


def replay_section(walks: list[dict[str, Any]]) -> str:
    """The viewer (controls, canvas, scripts) for ``walks``; must come before any other module
    script of the page (the import map)."""
    imports = {
        "three": _module(_asset(f"{_VENDOR}/three.module.min.js")),
        "three/addons/controls/OrbitControls.js": _module(_asset(f"{_VENDOR}/OrbitControls.js")),
    }
    data = json.dumps(walks, separators=(",", ":")).replace("</", "<\\/")
    app = _asset("report/replay_app.js")
    return f"""<section id="naogait-replay" style="max-width:1100px">
<div style="display:flex;gap:8px;align-items:center;flex-wrap:wrap;font:13px sans-serif">
<select data-role="gait" aria-label="walk"></select>
<button data-role="play" type="button">Pause</button>
<label>speed <select data-role="speed"><option value="0.25">0.25×</option>
<option value="0.5">0.5×</option><option value="1" selected>1×</option>
<option value="2">2×</option></select></label>
<input data-role="scrub" type="range" min="0" max="1" step="0.01" value="0"
 style="flex:1;min-width:200px" aria-label="time">
<span data-role="time" style="font-variant-numeric:tabular-nums"></span>
<label><input data-role="ghost" type="checkbox" checked> planned (ghost)</label>
<strong data-role="fall" style="color:#dc2626"></strong>
</div>
<canvas style="width:100%;height:560px;display:block;border:1px solid #ccd"></canvas>
<p style="font:12px sans-serif;color:#555">Drag to orbit, wheel to zoom, right-drag to pan.
Orange: the simulated robot; blue ghost: the planned motion; outlines: the planned
footprints (blue left, red right), faint until the foot lands there (an engine walk: the
footprints it took; grey: the ones its commands first asked for); green: the contact ZMP's trail;
violet: the support polygon; yellow bars: the 8 FSR readings (full height
{walks[0]["fsr_max"]:.0f} N).</p>
</section>
<script type="importmap">{json.dumps({"imports": imports})}</script>
<script type="application/json" id="naogait-replay-data">{data}</script>
<script type="module">
{app}
</script>
"""


def replay_page(walks: list[dict[str, Any]], title: str = "naogait replay") -> str:
    """A standalone HTML page with the replay of ``walks``."""
    names = ", ".join(str(w["name"]) for w in walks)
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>{html.escape(title)}: {html.escape(names)}</title>
<style>body{{font-family:sans-serif;max-width:1140px;margin:auto}}</style></head><body>
<h1>{html.escape(title)}: {html.escape(names)}</h1>
{replay_section(walks)}
<p style="font:11px sans-serif;color:#777">3D: {html.escape(three_version())} (MIT licence,
vendored in naogait/report/vendor/three/LICENSE).</p>
</body></html>
"""


__all__ = ["replay_page", "replay_section", "three_version"]
