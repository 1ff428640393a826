"""The outfit's viewer.html: one self-contained page that shows avatar.glb in three.js when opened by double-click.

From file:// Chromium runs no ES-module script and fetches no separate .glb, so the page inlines both: the three.js
bundle (viewer_assets/viewer.bundle.js, built by web/viewer/build.sh) in a classic <script>, and the GLB as base64.
Opening it fetches nothing, so it works offline and can be mailed as one file.
"""
import base64
import functools
import html
import os
from importlib import resources

_GLB_MAGIC = b"glTF"

# The page's markup and look; its behaviour (loading, framing, the garment list, the clip) is in the bundle,
# from web/viewer/entry.js, which finds the elements below by id.
_PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
html, body {{ margin: 0; height: 100%; overflow: hidden; background: #f2f3f5;
  font: 14px/1.4 system-ui, -apple-system, "Segoe UI", sans-serif; color: #22252b; }}
#viewer-canvas {{ display: block; width: 100vw; height: 100vh; touch-action: none; }}
#viewer-panel {{ position: fixed; top: 16px; left: 16px; min-width: 180px; max-width: 280px; padding: 12px 14px;
  background: rgba(255, 255, 255, 0.88); border-radius: 8px; box-shadow: 0 1px 4px rgba(0, 0, 0, 0.15); }}
#viewer-panel h1 {{ margin: 0 0 8px; font-size: 16px; font-weight: 600; overflow-wrap: anywhere; }}
#viewer-garments {{ list-style: none; margin: 0 0 10px; padding: 0; }}
#viewer-garments label {{ display: flex; align-items: center; gap: 8px; padding: 2px 0; cursor: pointer; }}
#viewer-garments .swatch {{ width: 12px; height: 12px; border-radius: 3px; border: 1px solid rgba(0, 0, 0, 0.2); }}
#viewer-play {{ width: 100%; padding: 5px 8px; font: inherit; border: 1px solid #c5c9d1; border-radius: 5px;
  background: #fff; cursor: pointer; }}
#viewer-play:disabled {{ color: #8a8f99; cursor: default; }}
#viewer-message {{ margin-top: 10px; color: #b3261e; }}
</style>
</head>
<body>
<canvas id="viewer-canvas"></canvas>
<div id="viewer-panel">
<h1>{title}</h1>
<ul id="viewer-garments"></ul>
<button id="viewer-play" type="button" disabled>Loading…</button>
<div id="viewer-message" hidden></div>
</div>
<script id="viewer-glb" type="application/octet-stream">{glb_base64}</script>
<script>
// Listens before the bundle runs, so that even an error while it loads reaches window.viewerError.
addEventListener("error", (event) => {{ if (window.viewerError === undefined) window.viewerError = event.message; }});
</script>
<script>{bundle}</script>
</body>
</html>
"""


@functools.cache
def _bundle() -> str:
    """three.js, GLTFLoader, OrbitControls and the page logic as one minified IIFE (about 650 KB)."""
    bundle = resources.files("smplicit_fit.avatar.viewer_assets").joinpath("viewer.bundle.js").read_text("utf-8")
    # Inside <script> these would end the element early or change how the HTML parser reads its text.
    if "</script" in bundle.lower() or "<!--" in bundle:
        raise RuntimeError("viewer.bundle.js holds '</script' or '<!--' and cannot be inlined; rebuild it with "
                           "web/viewer/build.sh")
    return bundle


def viewer_html(glb: bytes, title: str) -> str:
    """The viewer page for an avatar.

    Args:
        glb: the avatar as a binary glTF (.glb) file's bytes: metres, +Y up, facing +Z; one node per garment class
            (body, upper, pants, skirt, shoes, hair); its first animation, if any, loops.
        title: shown as the page's title and heading (plain text; escaped here).

    Returns:
        The whole HTML page (about 650 KB plus 4/3 of the GLB), which needs nothing else to open.
    """
    glb = bytes(glb)
    if glb[:4] != _GLB_MAGIC:
        raise ValueError(f"viewer_html: expected the bytes of a binary glTF (.glb) file, which start with b'glTF'; "
                         f"got {glb[:4]!r}")
    return _PAGE.format(title=html.escape(title), glb_base64=base64.b64encode(glb).decode("ascii"), bundle=_bundle())


def write_viewer(path: str, glb: bytes, title: str) -> None:
    """Writes viewer_html(glb, title) to `path` (e.g. the outfit folder's viewer.html)."""
    with open(os.fspath(path), "w", encoding="utf-8") as page:
        page.write(viewer_html(glb, title))
