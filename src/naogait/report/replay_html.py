"""The interactive 3D replay as HTML: one viewer for one or more walks, self-contained.

three.js (vendored from npm, MIT, ``report/vendor/three``; docs/replay.md says why), its orbit
controls and the viewer (``report/replay_app.js``) travel compressed
(:func:`naogait.report.packing.pack_text`); a small loader inflates them in the page with the
browser's ``DecompressionStream``, makes each a ``blob:`` module and points the viewer's and the
controls' imports at them, so the page needs no network and works from disk. The walks
(:func:`naogait.report.replay.replay_data`, packed frames) are a JSON block.
:func:`replay_section` is the part the report embeds (once per page);
:func:`replay_page` a standalone file (``simulate --replay``, ``walk --replay``).
"""

from __future__ import annotations

import html
import json
from importlib import resources
from typing import Any

from naogait.report.packing import pack_text

_VENDOR = "report/vendor/three"


def _asset(path: str) -> str:
    return resources.files("naogait").joinpath(path).read_text(encoding="utf-8")


#: The bare imports the loader rewrites (the controls' and the viewer's), checked at build.
THREE_IMPORT = ("from 'three'", 'from "three"')
CONTROLS_IMPORT = 'from "three/addons/controls/OrbitControls.js"'

_LOADER = """
const src = window.naogaitReplaySources
  || JSON.parse(document.getElementById("naogait-replay-src").textContent);
async function text(b64) {
  const bytes = Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0));
  const s = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate"));
  return await new Response(s).text();
}
const url = (t) => URL.createObjectURL(new Blob([t], { type: "text/javascript" }));
const three = url(await text(src.three));
const controls = url((await text(src.controls)).replace(%(orbit_from)s, `from '${three}'`));
const app = (await text(src.app)).replace(%(app_from)s, `from "${three}"`)
  .replace(%(app_controls)s, `from "${controls}"`);
await import(url(app));
"""


def _sources() -> dict[str, str]:
    """three.js, its orbit controls and the viewer, compressed; their imports checked."""
    three = _asset(f"{_VENDOR}/three.module.min.js")
    controls = _asset(f"{_VENDOR}/OrbitControls.js")
    app = _asset("report/replay_app.js")
    assert THREE_IMPORT[0] in controls and THREE_IMPORT[1] in app and CONTROLS_IMPORT in app
    return {"three": pack_text(three), "controls": pack_text(controls), "app": pack_text(app)}


#: The shared script of a report folder's pages (three.js, its controls and the viewer,
#: compressed), relative to the folder.
ASSET = "assets/naogait-3d.js"


def replay_asset() -> str:
    """The text of :data:`ASSET`: a classic script (pages opened from disk may load classic
    scripts from their folder, not modules) that hands the compressed sources to the loader."""
    return f"window.naogaitReplaySources = {json.dumps(_sources())};\n"


def three_version() -> str:
    """The vendored three.js release (e.g. ``three@0.160.0``)."""
    return _asset(f"{_VENDOR}/VERSION").split()[0]


def replay_section(walks: list[dict[str, Any]], asset: str = "") -> str:
    """The viewer (controls, canvas, scripts) for ``walks``: once per page (its element ids).
    With ``asset`` (a relative path to :func:`replay_asset`'s file) the sources are shared by
    the folder's pages instead of inlined (about 236 KB a page)."""
    data = json.dumps(walks, separators=(",", ":")).replace("</", "<\\/")
    loader = _LOADER % {
        "orbit_from": json.dumps(THREE_IMPORT[0]),
        "app_from": json.dumps(THREE_IMPORT[1]),
        "app_controls": json.dumps(CONTROLS_IMPORT),
    }
    sources = (
        f'<script src="{html.escape(asset)}"></script>'
        if asset
        else f'<script type="application/json" id="naogait-replay-src">{json.dumps(_sources())}'
        "</script>"
    )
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
{sources}
<script type="application/json" id="naogait-replay-data">{data}</script>
<script type="module">{loader}</script>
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


__all__ = ["ASSET", "replay_asset", "replay_page", "replay_section", "three_version"]
