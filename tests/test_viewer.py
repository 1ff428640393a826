"""viewer.html in a real browser: the system chromium (software WebGL2 through SwiftShader) under Playwright opens
the page from file:// as a person would by double-click, and the avatar must be drawn, listed and animated."""
import io
import shutil

import numpy as np
import pygltflib
import pytest
from PIL import Image

from smplicit_fit.avatar.viewer import viewer_html, write_viewer

BACKGROUND = np.array([0xF2, 0xF3, 0xF5])  # the page's background colour
BODY_COLOUR = (0.8, 0.1, 0.1, 1.0)  # red, linear baseColorFactor
UPPER_COLOUR = (0.1, 0.2, 0.8, 1.0)  # blue
CHROMIUM_FLAGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader"]  # WebGL2 with no GPU, headless


def _box(low, high, segments_y):
    """A closed axis-aligned box from `low` to `high` (metres), cut in `segments_y` rings along Y so it can bend.

    Returns (vertices (V, 3) float32, triangles (F, 3) uint16)."""
    (x0, y0, z0), (x1, y1, z1) = low, high
    ring = [(x0, z0), (x1, z0), (x1, z1), (x0, z1)]
    heights = np.linspace(y0, y1, segments_y + 1)
    vertices = np.array([(x, y, z) for y in heights for x, z in ring], np.float32)
    triangles = []
    for level in range(segments_y):
        for side in range(4):
            a, b = level * 4 + side, level * 4 + (side + 1) % 4
            triangles += [(a, a + 4, b), (b, a + 4, b + 4)]
    top = segments_y * 4
    triangles += [(0, 1, 2), (0, 2, 3), (top, top + 2, top + 1), (top, top + 3, top + 2)]
    return vertices, np.array(triangles, np.uint16)


def _avatar_glb(animated: bool = True) -> bytes:
    """A two-node avatar like the exporter's: a red `body` (a 1.7 m column) and a blue `upper` (a wider torso box),
    both skinned to a 2-joint skeleton (hips at 0 m, spine at 0.9 m); with `animated`, a 1 s clip sways the spine."""
    joints_y = np.array([0.0, 0.9], np.float32)
    parts = [("body", _box((-0.18, 0.0, -0.12), (0.18, 1.7, 0.12), 8), BODY_COLOUR),
             ("upper", _box((-0.26, 0.9, -0.17), (0.26, 1.5, 0.17), 3), UPPER_COLOUR)]
    blob, views, accessors = bytearray(), [], []

    def add(array, component, kind, target=None, bounds=False):
        while len(blob) % 4:
            blob.append(0)
        views.append(pygltflib.BufferView(buffer=0, byteOffset=len(blob), byteLength=array.nbytes, target=target))
        blob.extend(array.tobytes())
        flat = array.reshape(len(array), -1)
        accessors.append(pygltflib.Accessor(
            bufferView=len(views) - 1, componentType=component, count=len(array), type=kind,
            min=flat.min(0).tolist() if bounds else None, max=flat.max(0).tolist() if bounds else None))
        return len(accessors) - 1

    meshes, materials = [], []
    for name, (vertices, triangles), colour in parts:
        joint = (vertices[:, 1] >= joints_y[1]).astype(np.uint8)  # rigid halves: below or above the spine
        joints = np.zeros((len(vertices), 4), np.uint8)
        joints[:, 0] = joint
        weights = np.zeros((len(vertices), 4), np.float32)
        weights[:, 0] = 1.0
        attributes = pygltflib.Attributes(
            POSITION=add(vertices, pygltflib.FLOAT, pygltflib.VEC3, pygltflib.ARRAY_BUFFER, bounds=True),
            JOINTS_0=add(joints, pygltflib.UNSIGNED_BYTE, pygltflib.VEC4, pygltflib.ARRAY_BUFFER),
            WEIGHTS_0=add(weights, pygltflib.FLOAT, pygltflib.VEC4, pygltflib.ARRAY_BUFFER))
        indices = add(triangles.reshape(-1), pygltflib.UNSIGNED_SHORT, pygltflib.SCALAR, pygltflib.ELEMENT_ARRAY_BUFFER)
        materials.append(pygltflib.Material(name=name, pbrMetallicRoughness=pygltflib.PbrMetallicRoughness(
            baseColorFactor=list(colour), metallicFactor=0.0, roughnessFactor=0.8)))
        meshes.append(pygltflib.Mesh(name=name, primitives=[
            pygltflib.Primitive(attributes=attributes, indices=indices, material=len(materials) - 1)]))
    inverse_binds = np.stack([np.eye(4, dtype=np.float32)] * 2)
    inverse_binds[:, 3, 1] = -joints_y  # column-major: the translation is the last 4 floats
    skin = pygltflib.Skin(joints=[0, 1], inverseBindMatrices=add(inverse_binds, pygltflib.FLOAT, pygltflib.MAT4))
    nodes = [pygltflib.Node(name="hips", children=[1]),
             pygltflib.Node(name="spine", translation=[0.0, 0.9, 0.0]),
             pygltflib.Node(name="body", mesh=0, skin=0),
             pygltflib.Node(name="upper", mesh=1, skin=0)]
    animations = []
    if animated:
        times = np.array([[0.0], [0.5], [1.0]], np.float32)
        half_angle = np.radians(20.0) / 2
        sway = np.array([[0, 0, 0, 1], [0, 0, np.sin(half_angle), np.cos(half_angle)], [0, 0, 0, 1]], np.float32)
        sampler = pygltflib.AnimationSampler(input=add(times, pygltflib.FLOAT, pygltflib.SCALAR, bounds=True),
                                             output=add(sway, pygltflib.FLOAT, pygltflib.VEC4))
        animations.append(pygltflib.Animation(name="sway", samplers=[sampler], channels=[
            pygltflib.AnimationChannel(sampler=0, target=pygltflib.AnimationChannelTarget(node=1, path="rotation"))]))
    gltf = pygltflib.GLTF2(scene=0, scenes=[pygltflib.Scene(nodes=[0, 2, 3])], nodes=nodes, meshes=meshes,
                           materials=materials, skins=[skin], animations=animations, accessors=accessors,
                           bufferViews=views, buffers=[pygltflib.Buffer(byteLength=len(blob))])
    gltf.set_binary_blob(bytes(blob))
    return b"".join(gltf.save_to_bytes())


@pytest.fixture(scope="module")
def launch():
    """launch(flags) -> a headless system chromium with those command-line flags."""
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed (pip install playwright)")
    chromium = shutil.which("chromium")
    if chromium is None:
        pytest.skip("chromium is not installed (apt-get install chromium)")
    with sync_api.sync_playwright() as playwright:
        yield lambda flags: playwright.chromium.launch(executable_path=chromium, args=flags)


@pytest.fixture(scope="module")
def browser(launch):
    browser = launch(CHROMIUM_FLAGS)
    yield browser
    browser.close()


@pytest.fixture
def open_viewer(browser, tmp_path):
    """Writes the viewer of a GLB, opens it from file:// and waits until it is drawn; fails on any console error,
    page error, window.viewerError, or request (the page must need nothing but itself)."""
    pages, problems = [], []

    def open_page(glb: bytes, title: str = "Test outfit"):
        path = tmp_path / f"viewer-{len(pages)}.html"
        write_viewer(str(path), glb, title)
        page = browser.new_page(viewport={"width": 800, "height": 600})
        pages.append(page)
        page.on("console", lambda message: message.type == "error" and problems.append(f"console: {message.text}"))
        page.on("pageerror", lambda error: problems.append(f"page error: {error}"))
        page.on("request", lambda request: request.url != path.as_uri() and problems.append(f"fetch: {request.url}"))
        page.goto(path.as_uri())
        page.wait_for_function("window.viewerReady === true || window.viewerError !== undefined", timeout=30_000)
        assert page.evaluate("window.viewerError") is None
        return page

    yield open_page
    for page in pages:
        page.close()
    assert not problems, problems


def _canvas_pixels(page) -> np.ndarray:
    """The canvas as drawn, without the panel over it: (height, width, 3) uint8 sRGB."""
    page.evaluate("() => new Promise(requestAnimationFrame)")  # let a frame after the last change reach the screen
    png = page.locator("#viewer-canvas").screenshot(style="#viewer-panel { visibility: hidden; }")
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def _red(pixels):
    r, g, b = (pixels[..., i].astype(int) for i in range(3))
    return (r > g + 60) & (r > b + 60)


def _blue(pixels):
    r, g, b = (pixels[..., i].astype(int) for i in range(3))
    return (b > r + 60) & (b > g + 30)


def test_the_page_draws_the_avatar_in_its_colours(open_viewer):
    page = open_viewer(_avatar_glb())
    pixels = _canvas_pixels(page)
    assert np.abs(pixels[5, 5].astype(int) - BACKGROUND).max() <= 3, "the background should be the page's light grey"
    not_background = np.abs(pixels.astype(int) - BACKGROUND).max(-1) > 12
    assert not_background.mean() > 0.08, "the canvas is (nearly) blank"
    assert _red(pixels).mean() > 0.01, "the red body is not drawn"
    assert _blue(pixels).mean() > 0.02, "the blue upper garment is not drawn"
    assert page.locator("#viewer-panel h1").inner_text() == "Test outfit"


def test_unticking_a_garment_hides_it(open_viewer):
    page = open_viewer(_avatar_glb(animated=False))  # still, so that the pixels before and after compare
    labels = page.locator("#viewer-garments label").all_inner_texts()
    assert [label.strip() for label in labels] == ["body", "upper"]
    before = _canvas_pixels(page)
    page.get_by_label("upper").uncheck()
    assert page.evaluate("[window.viewerNodes.upper.visible, window.viewerNodes.body.visible]") == [False, True]
    after = _canvas_pixels(page)
    assert _blue(before).mean() > 0.02, "the upper garment is not drawn"
    assert _blue(after).mean() < 0.001, "the upper garment is still drawn"
    assert _red(after).mean() > _red(before).mean() + 0.01, "the body should show where the upper garment was"
    page.get_by_label("upper").check()
    assert np.array_equal(_canvas_pixels(page), before)


def test_the_first_clip_loops_and_pauses(open_viewer):
    page = open_viewer(_avatar_glb())
    assert page.evaluate("window.viewerAction.getClip().name") == "sway"
    assert page.evaluate("window.viewerAction.loop") == 2201  # THREE.LoopRepeat
    page.wait_for_function("window.viewerAction.time > 0.2", timeout=10_000)
    spine = "window.viewerNodes.body.skeleton.bones[1].quaternion.z"
    spine_before = page.evaluate(spine)
    page.wait_for_function(f"{spine} !== {spine_before!r}", timeout=5_000)  # the mixer moves the skeleton's bone
    page.locator("#viewer-play").click()
    assert page.evaluate("window.viewerAction.paused") is True
    paused_at = page.evaluate("window.viewerAction.time")
    page.wait_for_timeout(200)
    assert page.evaluate("window.viewerAction.time") == paused_at
    assert page.locator("#viewer-play").inner_text().startswith("Play")


def test_a_still_avatar_has_nothing_to_play(open_viewer):
    page = open_viewer(_avatar_glb(animated=False))
    assert page.evaluate("window.viewerAction") is None
    assert page.locator("#viewer-play").is_disabled()


def test_a_browser_without_webgl_is_told_so(launch, tmp_path):
    path = tmp_path / "viewer.html"
    write_viewer(str(path), _avatar_glb(), "no WebGL")
    browser = launch(["--disable-3d-apis"])
    page = browser.new_page()
    page.goto(path.as_uri())
    page.wait_for_function("window.viewerError !== undefined", timeout=30_000)
    assert "WebGL" in page.evaluate("window.viewerError")
    assert "WebGL" in page.locator("#viewer-message").inner_text()
    assert page.evaluate("window.viewerReady") is None
    browser.close()


def test_the_title_is_text_not_markup():
    page = viewer_html(_avatar_glb(animated=False), "<b>Ann & co</b>")
    assert "<title>&lt;b&gt;Ann &amp; co&lt;/b&gt;</title>" in page
    assert "<h1>&lt;b&gt;Ann &amp; co&lt;/b&gt;</h1>" in page


def test_bytes_that_are_not_a_glb_are_refused():
    with pytest.raises(ValueError, match="binary glTF"):
        viewer_html(b'{"asset": {"version": "2.0"}}', "json, not glb")


@pytest.mark.slow  # an outfit made, a 10 MB page: about 20 s alone, 50 s on a busy machine
def test_an_outfits_own_viewer_shows_its_rigged_avatar(open_viewer, anny_body):
    """The page a fit writes, on the avatar the exporter writes: every mesh listed and drawn, the clip playing
    and moving the skeleton."""
    from smplicit_fit.avatar.files import outfit_avatar
    from smplicit_fit.avatar.gltf import avatar_glb

    from .outfit_fixture import make_outfit

    page = open_viewer(avatar_glb(outfit_avatar(make_outfit(anny_body), anny_body)), "prototypes")
    labels = page.locator("#viewer-garments label").all_inner_texts()
    assert [label.strip() for label in labels] == ["body", "upper", "pants"]
    pixels = _canvas_pixels(page)
    assert (np.abs(pixels.astype(int) - BACKGROUND).max(-1) > 12).mean() > 0.05, "the canvas is (nearly) blank"
    assert _blue(pixels).mean() > 0.005, "the blue T-shirt is not drawn"
    assert page.evaluate("window.viewerAction.getClip().name") == "pose"
    elbow = ("window.viewerNodes.body.skeleton.bones.find(b => b.name === 'lowerarm01L' || "
             "b.name === 'lowerarm01.L').quaternion.x")
    start = page.evaluate(elbow)
    page.wait_for_function(f"{elbow} !== {start!r}", timeout=10_000)
