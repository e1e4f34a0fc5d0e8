"""Vendor three.js from the npm registry into the package (run by a developer, not by CI).

Run: python tools/vendor_three.py [VERSION]
Fetches ``three@VERSION`` with ``npm pack`` (the registry's tarball, checked by npm against
its integrity hash), and copies into ``src/naogait/report/vendor/three/``:
``three.module.min.js`` (the library), ``OrbitControls.js`` (its orbit/zoom/pan addon,
unmodified), ``LICENSE`` (MIT) and ``VERSION``. The replay (docs/replay.md) inlines them into
each HTML file, so reports work offline from disk.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

DEFAULT = "0.160.0"
DEST = Path(__file__).resolve().parents[1] / "src" / "naogait" / "report" / "vendor" / "three"
FILES = {
    "package/build/three.module.min.js": "three.module.min.js",
    "package/examples/jsm/controls/OrbitControls.js": "OrbitControls.js",
    "package/LICENSE": "LICENSE",
}


def main(argv: list[str]) -> int:
    version = argv[0] if argv else DEFAULT
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run(
            ["npm", "pack", f"three@{version}", "--silent"],
            cwd=tmp,
            check=True,
            capture_output=True,
            text=True,
        ).stdout.split()[-1]
        with tarfile.open(Path(tmp) / out) as tar:
            tar.extractall(tmp, members=[tar.getmember(m) for m in FILES], filter="data")
        DEST.mkdir(parents=True, exist_ok=True)
        for src, name in FILES.items():
            shutil.copyfile(Path(tmp) / src, DEST / name)
    (DEST / "VERSION").write_text(f"three@{version} (npm registry, npm pack)\n")
    print(f"vendored three@{version} into {DEST}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
