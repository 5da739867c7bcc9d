"""The animation (issue 4): pose math of the keys, the joints of the exported poses, the VRML97 and
X3D files read by independent readers (pyvrml97, x3d.py), the offline X3DOM page in headless Chromium."""

import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from conftest import as_result, paper_torques, run
from figure_checks import check_all, text_px
from PIL import Image
from scipy.spatial.transform import Rotation

from finger_fmu import plots, results
from finger_fmu.animation import X3domMissing, export_all, find_x3dom, sample
from finger_fmu.animation.keys import (
    CONTACT_LENGTH,
    LINKS,
    base_plate,
    joint_points,
    link_sizes,
    rotation_matrix,
    shows,
    string_ends,
)
from finger_fmu.animation.scene import (
    BASE_COLOUR,
    COLOURS,
    CONTACT_COLOUR,
    FIELD_OF_VIEW,
    OBJECT_COLOUR,
    SLACK_COLOUR,
    STOP_COLOUR,
    TAUT_COLOUR,
    build,
)
from finger_fmu.animation.video import gif_frames
from finger_fmu.animation.vrml import vrml
from finger_fmu.animation.x3d import x3d
from finger_fmu.cli import main
from finger_fmu.models.finger.tables import FingerParams

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM = Path("/usr/bin/chromium")
POSE_BLOCKS = ("r_A", "r_P", "rot_A", "rot_P")
GIF_SIDE, TEXT_PX = 600, 12  # px: the GIF's shorter side, its smallest word (legend, ticks) at least


@pytest.fixture(scope="module")
def paper():
    """The paper scenario, 5 s: rot_A[1] passes pi after 3.7 s, so the FMU's axis of link 1 flips."""
    return as_result(*run(T=5.0), blocks=POSE_BLOCKS)


@pytest.fixture(scope="module")
def keys(paper):
    return sample(paper)


@pytest.fixture(scope="module")
def viewer():
    try:
        return find_x3dom(ROOT / "viewer")
    except FileNotFoundError as e:
        pytest.fail(str(e))


def link_rows(result, rows, link):
    """Centre of mass (n, 3) and axis-angle (n, 4) of link 'A1'.. in result rows."""
    side, i = link
    return (
        np.column_stack([result[f"r_{side}[{i},{k}]"][rows] for k in (1, 2, 3)]),
        np.column_stack([result[f"rot_{side}[{i},{k}]"][rows] for k in (1, 2, 3, 4)]),
    )


# (a) pose math


def test_keys_are_the_link_rotations_without_flips(paper, keys):
    rows = np.searchsorted(paper["time"], keys.time)
    np.testing.assert_array_equal(paper["time"][rows], keys.time)
    np.testing.assert_allclose(np.diff(keys.time), 0.02, atol=1e-12)  # 50 keys per simulated second
    assert keys.time[-1] == 5.0
    fmu_axis_flips = 0
    for j, link in enumerate(LINKS):
        r, rot = link_rows(paper, rows, link)
        np.testing.assert_array_equal(keys.position[j], r)
        fmu_axis_flips += np.count_nonzero(np.sum(rot[1:, :3] * rot[:-1, :3], axis=1) < 0.0)
        key = keys.rotation[j]
        np.testing.assert_allclose(np.linalg.norm(key[:, :3], axis=1), 1.0, atol=1e-12)
        expected = Rotation.from_rotvec(rot[:, :3] * rot[:, 3:]).as_matrix()
        np.testing.assert_allclose(Rotation.from_rotvec(key[:, :3] * key[:, 3:]).as_matrix(), expected, atol=1e-9)
        np.testing.assert_allclose(rotation_matrix(key), expected, atol=1e-9)
        q = np.column_stack([np.cos(key[:, 3] / 2), np.sin(key[:, 3] / 2)[:, None] * key[:, :3]])
        dots = np.sum(q[1:] * q[:-1], axis=1)
        assert dots.min() >= 0.0
        # each step between keys is far from the half turn where the short way (slerp) is ambiguous
        assert 2 * np.arccos(min(dots.min(), 1.0)) < 0.5
    assert fmu_axis_flips > 0  # the FMU's axis flips (angle through pi); the keys' do not


def test_a_turn_past_pi_keeps_its_axis_and_the_identity_gets_the_joint_axis():
    t = np.linspace(0.0, 1.0, 101)
    phi = 1.5 * np.pi * t  # about +z; written as the FMU does: angle in [0, pi], axis -z past pi
    rot = (0 * t, 0 * t, np.where(phi <= np.pi, 1.0, -1.0), np.where(phi <= np.pi, phi, 2 * np.pi - phi))
    result = {"time": t}  # a mapping works as a result too
    for side, i in LINKS:
        result |= {f"rot_{side}[{i},{k}]": v for k, v in enumerate(rot, 1)}
        result |= {f"r_{side}[{i},{k}]": 0 * t for k in (1, 2, 3)}
    keys = sample(result, rate=100.0)
    assert len(keys.time) == 101
    np.testing.assert_allclose(keys.rotation[..., :3], np.broadcast_to([0.0, 0.0, 1.0], (6, 101, 3)), atol=1e-15)
    np.testing.assert_allclose(keys.rotation[..., 3], np.broadcast_to(phi, (6, 101)), atol=1e-12)


def test_keys_take_the_rows_nearest_to_the_rate_and_the_last_row(paper):
    keys = sample(paper[:1001], rate=3.0)  # 0 to 1 s
    np.testing.assert_allclose(keys.time, [0.0, 0.333, 0.667, 1.0], atol=1e-12)
    with pytest.raises(ValueError, match="positive time"):
        sample(paper[:1])


# (b) the joints of the exported poses


def test_joint_points_of_the_poses_meet_within_the_joint_compliance(keys):
    p = FingerParams()
    sizes = link_sizes(p)
    gaps = []
    for side in "AP":
        previous = np.broadcast_to(p[f"r_base_{side}"], keys.position.shape[1:])  # joint 1 at the base
        for i in (1, 2, 3):
            j = LINKS.index(f"{side}{i}")
            R = Rotation.from_rotvec(keys.rotation[j, :, :3] * keys.rotation[j, :, 3:])
            half = np.array([0.5 * sizes[j, 0], 0.0, 0.0])
            proximal, distal = keys.position[j] - R.apply(half), keys.position[j] + R.apply(half)
            np.testing.assert_allclose(joint_points(keys, p)[j], np.stack([proximal, distal], axis=1), atol=1e-12)
            gaps.append(np.linalg.norm(proximal - previous, axis=1).max())
            previous = distal
    assert max(gaps) < 1e-5, gaps  # m, the translational couplings' compliance


# (c) VRML97


def has_event(node, name: str, out: bool) -> bool:
    """Whether pyvrml97's definition of node has eventOut (out) / eventIn `name` (or the exposedField)."""
    event = getattr(type(node), name, None)
    if event is not None and getattr(event, "direction", None) == int(out):
        return True
    base = re.sub(r"_changed$", "", name) if out else re.sub(r"^set_", "", name)
    return getattr(getattr(type(node), base, None), "exposure", 0) == 1


@pytest.fixture(scope="module")
def scene(keys):
    return build(keys, speed=2.0)


def test_vrml97_reads_back_in_an_independent_parser(scene, keys):
    from vrml.vrml97 import parser  # pyvrml97

    text = vrml(scene)
    assert text.startswith("#VRML V2.0 utf8\n")
    ok, (_, world, _), consumed = parser.buildParser().parse(text)  # raises on a syntax, node or field error
    assert ok and consumed == len(text)
    defs = {n.DEF: n for n in world.children if n.DEF}
    clock = defs["CLOCK"]
    assert clock.loop and clock.cycleInterval == pytest.approx(keys.duration / 2.0)
    np.testing.assert_allclose(defs["BASES"].translation, base_plate()[0], rtol=1e-7)  # fixed: no ROUTE to it
    sizes, colours = link_sizes(), {}
    for j, link in enumerate(LINKS):
        transform, pos, rot = defs[link], defs[f"{link}_POS"], defs[f"{link}_ROT"]
        assert len(pos.key) == len(pos.keyValue) == len(rot.key) == len(rot.keyValue) == len(keys.time)
        np.testing.assert_allclose(pos.key, keys.fraction, atol=1e-9)
        np.testing.assert_allclose(rot.key, keys.fraction, atol=1e-9)
        np.testing.assert_allclose(pos.keyValue, keys.position[j], atol=1e-9)
        np.testing.assert_allclose(rot.keyValue, keys.rotation[j], atol=1e-8)
        np.testing.assert_allclose(transform.translation, keys.position[j, 0], rtol=1e-7)
        box = transform.children[0]
        np.testing.assert_allclose(box.geometry.size, sizes[j], rtol=1e-7)  # pyvrml97: SFVec3f in float32
        colours.setdefault(link[0], tuple(box.appearance.material.diffuseColor))
    assert colours == {s: pytest.approx(c) for s, c in COLOURS.items()} and colours["A"] != colours["P"]
    routes = {(r.source.DEF, r.sourceField, r.destination.DEF, r.destinationField) for r in world.routes}
    assert len(routes) == len(world.routes) == 4 * len(LINKS)
    for r in world.routes:
        assert defs[r.source.DEF] is r.source and defs[r.destination.DEF] is r.destination
        assert has_event(r.source, r.sourceField, out=True) and has_event(r.destination, r.destinationField, out=False)
    for link in LINKS:
        assert {("CLOCK", "fraction_changed", f"{link}_{k}", "set_fraction") for k in ("POS", "ROT")} <= routes
        assert {
            (f"{link}_POS", "value_changed", link, "set_translation"),
            (f"{link}_ROT", "value_changed", link, "set_rotation"),
        } <= routes
    # the Viewpoint (looking along -z) sees every joint at every key
    viewpoint = next(n for n in world.children if type(n).__name__ == "Viewpoint")
    points = joint_points(keys).reshape(-1, 3)
    reach = (viewpoint.position[2] - points[:, 2]) * np.tan(viewpoint.fieldOfView / 2)
    assert np.all(np.abs(points[:, :2] - viewpoint.position[:2]) <= reach[:, None])


# (d) X3D


def typed(text: str, kind: str):
    """An X3D XML attribute as the Python value x3d.py expects for field type `kind`."""
    if kind == "SFBool":
        assert text in ("true", "false")
        return text == "true"
    if kind == "SFString":
        return text
    if kind == "MFString":
        return re.findall(r'"((?:[^"\\]|\\.)*)"', text)
    numbers = [float(x) for x in re.split(r"[\s,]+", text.strip())]
    if kind in ("SFFloat", "SFTime"):
        (number,) = numbers
        return number
    if kind.startswith("SF"):
        return tuple(numbers)
    if kind == "MFFloat":
        return numbers
    width = {"MFVec3f": 3, "MFColor": 3, "MFRotation": 4}[kind]
    assert len(numbers) % width == 0
    return [tuple(numbers[k : k + width]) for k in range(0, len(numbers), width)]


def check_with_the_x3d_object_model(element, X) -> None:
    """Every element a node of x3d.py (the X3D Unified Object Model), every attribute a field of it whose
    value x3d.py accepts for its type, every child element in a node field of its parent."""
    cls = getattr(X, element.tag)
    kinds = {name: kind.__name__ for name, _, kind, *_ in cls.FIELD_DECLARATIONS()}
    cls(**{name: typed(v, kinds[name]) for name, v in element.attrib.items()})  # raises X3DTypeError, X3DValueError
    for child in element:
        if child.tag != "ROUTE":
            assert kinds[getattr(X, child.tag).CONTAINERFIELD_DEFAULT()] in ("SFNode", "MFNode")
        check_with_the_x3d_object_model(child, X)


def test_x3d_is_the_same_scene_and_valid_for_the_x3d_object_model(scene, keys):
    from x3d import x3d as X  # x3d.py, the X3D Python Scene Access Interface Library

    text = x3d(scene)
    assert text.startswith('<?xml version="1.0" encoding="UTF-8"?>\n<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 3.3//EN"')
    root = ET.fromstring(text)
    assert root.tag == "X3D" and root.get("profile") == "Interchange" and root.get("version") == "3.3"
    (world,) = root.findall("Scene")
    check_with_the_x3d_object_model(world, X)
    defs = {e.get("DEF"): e for e in world.iter() if e.get("DEF")}
    assert defs["CLOCK"].tag == "TimeSensor" and defs["CLOCK"].get("loop") == "true"
    assert float(defs["CLOCK"].get("cycleInterval")) == pytest.approx(keys.duration / 2.0)
    for j, link in enumerate(LINKS):
        assert defs[link].tag == "Transform"
        for kind, tag, values in (
            ("POS", "PositionInterpolator", keys.position[j]),
            ("ROT", "OrientationInterpolator", keys.rotation[j]),
        ):
            e = defs[f"{link}_{kind}"]
            assert e.tag == tag
            np.testing.assert_allclose(typed(e.get("key"), "MFFloat"), keys.fraction, atol=1e-9)
            np.testing.assert_allclose(
                typed(e.get("keyValue"), "MFVec3f" if kind == "POS" else "MFRotation"), values, atol=1e-8
            )
    routes = [(r.get("fromNode"), r.get("fromField"), r.get("toNode"), r.get("toField")) for r in world.iter("ROUTE")]
    assert all(r[0] in defs and r[2] in defs for r in routes)
    # the ROUTEs are those of the .wrl (whose fields pyvrml97 checked): the nodes are VRML97's in both
    assert sorted(routes) == sorted(re.findall(r"^ROUTE (\w+)\.(\w+) TO (\w+)\.(\w+)$", vrml(scene), re.M))


# export_all, the command line, where X3DOM comes from


@pytest.fixture(scope="module")
def exported(paper, viewer, tmp_path_factory):
    """export_all of the first 2 s of the paper scenario: (result, folder, paths)."""
    out = tmp_path_factory.mktemp("animation")
    return paper[:2001], out, export_all(paper[:2001], out, viewer_dir=viewer)


@pytest.mark.slow
def test_export_all_writes_every_file(exported):
    _, out, paths = exported
    names = ["finger.wrl", "finger.x3d", "finger.html", "x3dom.js", "x3dom.css", "finger.gif"]
    assert paths == [out / n for n in names] and all(p.stat().st_size > 0 for p in paths)
    assert "X3DOM 1.8.3" in (out / "x3dom.js").read_text()[:200]
    page = (out / "finger.html").read_text()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", page)  # nothing from the network
    gif = Image.open(out / "finger.gif")
    assert gif.n_frames == 51 and gif.info["duration"] == 40  # 2 s at 25 frames per second, real time
    assert min(gif.size) >= GIF_SIDE, gif.size
    frame = np.asarray(gif.convert("RGB"), dtype=int)
    assert all(colour_mask(frame, side).sum() > 200 for side in "AP")
    plate = np.all(np.abs(frame - 255 * np.array(BASE_COLOUR)) < 10, axis=-1)
    assert plate.sum() > 50  # the base plate


def test_the_gif_is_large_and_reads_at_a_glance(keys):
    fig, _ = gif_frames(keys)
    check_all(fig)
    assert min(fig.bbox.width, fig.bbox.height) >= GIF_SIDE and text_px(fig) >= TEXT_PX, (fig.bbox, text_px(fig))
    plots.pyplot().close(fig)


@pytest.mark.slow
def test_the_gif_is_mostly_plot_its_legend_off_it_and_every_frame_inside_it(keys):
    fig, draw = gif_frames(keys)
    ax, (legend,) = fig.axes[0], fig.legends
    fig.canvas.draw()
    area, key, page = ax.get_window_extent(), legend.get_window_extent(), fig.bbox
    assert not key.overlaps(area) and key.width * key.height < 0.05 * page.width * page.height
    assert area.width * area.height > 0.45 * page.width * page.height, (area, page)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    for n in range(len(keys.time)):
        draw(n)
        for patch in ax.patches:
            x, y = np.asarray(patch.get_xy()).T
            assert x0 <= x.min() and x.max() <= x1 and y0 <= y.min() and y.max() <= y1, (n, patch.get_label())
    plots.pyplot().close(fig)


@pytest.mark.slow
def test_without_x3dom_the_rest_is_written_and_the_warning_says_how_to_get_it(paper, tmp_path):
    with pytest.warns(X3domMissing, match=r"npm ci --prefix viewer"):
        paths = export_all(paper[:101], tmp_path, viewer_dir=tmp_path / "nowhere")
    assert [p.name for p in paths] == ["finger.wrl", "finger.x3d", "finger.html", "finger.gif"]
    assert not (tmp_path / "x3dom.js").exists()


def test_x3dom_is_found_from_the_environment_then_the_working_directory(viewer, tmp_path, monkeypatch):
    monkeypatch.setenv("FINGER_FMU_X3DOM", str(viewer))
    monkeypatch.chdir(tmp_path)
    assert find_x3dom() == viewer
    monkeypatch.delenv("FINGER_FMU_X3DOM")
    with pytest.raises(FileNotFoundError, match=r"npm ci --prefix viewer"):
        find_x3dom()
    monkeypatch.chdir(ROOT)
    assert find_x3dom() == ROOT / "viewer" / "node_modules" / "x3dom"


@pytest.mark.slow
def test_command_line_animates_a_result_csv(paper, viewer, tmp_path, capsys):
    csv = tmp_path / "result.csv"
    results.write_csv(paper[:301], csv)
    main(
        [
            "animate",
            str(csv),
            "--out",
            str(tmp_path / "anim"),
            "--rate",
            "20",
            "--speed",
            "0.5",
            "--viewer-dir",
            str(viewer.parents[1]),
        ]
    )  # viewer/, holding node_modules/x3dom
    printed = capsys.readouterr().out.split()
    assert printed == [
        str(tmp_path / "anim" / n)
        for n in ("finger.wrl", "finger.x3d", "finger.html", "x3dom.js", "x3dom.css", "finger.gif")
    ]
    root = ET.parse(tmp_path / "anim" / "finger.x3d").getroot()
    clock = root.find(".//TimeSensor")
    assert float(clock.get("cycleInterval")) == pytest.approx(0.6)  # 0.3 s at half speed
    assert len(typed(root.find(".//PositionInterpolator").get("key"), "MFFloat")) == 7  # 20 keys/s over 0.3 s


# (e) the page in a real browser


def colour_mask(image: np.ndarray, side: str) -> np.ndarray:
    """Pixels (RGB 0-255) of side's colour: red well above blue (orange) or blue well above red."""
    sign = np.sign(COLOURS[side][0] - COLOURS[side][2])
    return sign * (image[..., 0] - image[..., 2]) > 80


def chromium(page: str, output: str, tmp_path: Path, budget_ms: int = 4000) -> subprocess.CompletedProcess:
    """Headless Chromium, offline, on the page URL (file:// with its query); output: --screenshot=PNG or --dump-dom."""
    profile = tmp_path / f"profile{len(list(tmp_path.glob('profile*')))}"
    command = [
        str(CHROMIUM),
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--host-resolver-rules=MAP * ~NOTFOUND",
        f"--user-data-dir={profile}",
        output,
        "--window-size=800,600",
        f"--virtual-time-budget={budget_ms}",
        # without it Chromium 156 never ends some screenshots of a virtual-time budget (the grasp page: 3
        # of 8 runs hung past 15 s, 0 of 24 with it)
        "--run-all-compositor-stages-before-draw",
        page,
    ]
    return subprocess.run(command, capture_output=True, text=True, timeout=60)


def screenshot(page: Path, t: float, tmp_path: Path) -> np.ndarray:
    png = tmp_path / f"t{t:g}.png"
    done = chromium(f"{page.as_uri()}?t={t:g}", f"--screenshot={png}", tmp_path)
    assert png.is_file(), done.stderr[-2000:]
    return np.asarray(Image.open(png).convert("RGB"), dtype=int)


def clock(page: str, tmp_path: Path, budget_ms: int) -> float:
    """The simulated time the page's clock shows after budget_ms of (virtual) time, s."""
    done = chromium(page, "--dump-dom", tmp_path, budget_ms)
    shown = re.search(r'<span id="clock">t = ([0-9.]+) s</span>', done.stdout)
    assert shown, done.stdout[:2000] + done.stderr[-2000:]
    return float(shown.group(1))


def pixel_of(points: np.ndarray, viewpoint: np.ndarray, size=(800, 600)) -> np.ndarray:
    """Where inertial points land on the canvas (x right, y down, px); fieldOfView spans the height."""
    scale = 0.5 * size[1] / ((viewpoint[2] - points[..., 2]) * np.tan(FIELD_OF_VIEW / 2))
    return np.stack(
        [
            0.5 * size[0] + scale * (points[..., 0] - viewpoint[0]),
            0.5 * size[1] - scale * (points[..., 1] - viewpoint[1]),
        ],
        axis=-1,
    )


@pytest.mark.skipif(
    not CHROMIUM.exists(), reason="needs Debian's chromium at /usr/bin/chromium (apt-get install -y chromium)"
)
@pytest.mark.slow
def test_the_page_renders_both_fingers_offline_and_pauses_at_t(exported, tmp_path):
    result, out, _ = exported
    keys = sample(result)
    viewpoint = np.array(typed(ET.parse(out / "finger.x3d").getroot().find(".//Viewpoint").get("position"), "SFVec3f"))
    lengths = link_sizes()[:, 0]

    def expected_centre(side, t):  # px: the links' centres of mass on the canvas, weighted by their length
        links = [j for j, link in enumerate(LINKS) if link[0] == side]
        centres = pixel_of(keys.position[links, np.searchsorted(keys.time, t)], viewpoint)
        return np.average(centres, axis=0, weights=lengths[links])

    images, seen = {}, {}
    for t in (0.5, 1.5):
        images[t] = screenshot(out / "finger.html", t, tmp_path)
        assert images[t].shape == (600, 800, 3) and images[t].reshape(-1, 3).std(axis=0).max() > 10  # not blank
        for side in "AP":
            mask = colour_mask(images[t], side)
            assert mask.sum() > 1000, f"the {side} finger is not visible at t = {t} s"
            seen[side, t] = np.argwhere(mask)[:, ::-1].mean(axis=0)  # (x, y) px
    assert np.mean(np.any(images[0.5] != images[1.5], axis=-1)) > 0.005  # the two times differ
    centre, _, _ = base_plate()  # the base plate, fixed, between the fingers' joints 1: grey at its centre
    for t in (0.5, 1.5):
        x, y = np.round(pixel_of(centre, viewpoint)).astype(int)
        r, g, b = images[t][y, x]
        assert abs(r - g) < 12 and abs(g - b) < 12 and 60 < r < 235, (t, (r, g, b))
    for side in "AP":  # each finger is where the result has it at that time, not at the other time
        for t, other in ((0.5, 1.5), (1.5, 0.5)):
            error = np.linalg.norm(seen[side, t] - expected_centre(side, t))
            assert error < 12 and error < 0.5 * np.linalg.norm(seen[side, t] - expected_centre(side, other)), (
                side,
                t,
                error,
            )


@pytest.mark.skipif(
    not CHROMIUM.exists(), reason="needs Debian's chromium at /usr/bin/chromium (apt-get install -y chromium)"
)
@pytest.mark.slow
def test_the_page_shows_the_simulated_time_playing_and_paused(exported, tmp_path):
    _, out, _ = exported
    page = (out / "finger.html").as_uri()
    assert clock(page + "?t=1.25", tmp_path, 2000) == pytest.approx(1.25, abs=0.005)
    shown = [clock(page, tmp_path, budget) for budget in (1500, 3000)]
    assert 0.0 < shown[0] <= 2.0 and 0.0 < shown[1] <= 2.0 and shown[0] != shown[1], shown  # running, in the clip


# (f) what the real string-tubes, end stops and an object add (issues 11 and 12)

REAL = FingerParams(anatomical_limits=True, one_way=True, T0_S=0.05, mu_S=0.15)
GRASP = FingerParams(object=1, R_O=0.02, one_way=True, T0_S=0.02)


@pytest.fixture(scope="module")
def real():
    """Ten times the paper's torques with pretensioned one-way strings, tube friction and anatomical limits:
    strings go slack and joints reach their stops within 2 s."""
    return as_result(*run(REAL, T=2.0, torques=lambda t: 10 * paper_torques(t)))


@pytest.fixture(scope="module")
def grasp():
    """The passive finger closes on a 40 mm cylinder (torques ramped to 10, 20, 40 times eqs 7-9 in 1 s)."""
    return as_result(*run(GRASP, T=2.0, torques=lambda t: np.outer(np.minimum(t, 1.0), [0.01, 0.005, 0.002])))


def test_the_paper_scenario_shows_nothing_more(paper):
    """A result with every output (taut strings, no stop torque) and the default parameters: the same scene
    as from the poses alone, without strings, stop colours or an object."""
    full = as_result(*run(T=1.0))
    assert shows(full) == {"strings": False, "stops": False, "object": 0}
    poses_only = sample(paper[:1001])
    assert not sample(full).extras
    assert vrml(build(sample(full))) == vrml(build(poses_only))
    assert x3d(build(sample(full))) == x3d(build(poses_only))


def defs_of(text: str) -> dict:
    from vrml.vrml97 import parser  # pyvrml97

    ok, (_, world, _), consumed = parser.buildParser().parse(text)
    assert ok and consumed == len(text)
    found = {}

    def walk(node):
        if getattr(node, "DEF", None):
            found[node.DEF] = node
        for name in ("children", "appearance", "material", "geometry"):
            child = getattr(node, name, None)
            for c in child if isinstance(child, list) else [child] if child is not None else []:
                walk(c)

    for n in world.children:
        walk(n)
    return found


def rod_ends(defs, name, n):
    """The two ends of rod `name` (a unit-height cylinder along y) at key n, from its interpolators."""
    centre = np.array(defs[f"{name}_POS"].keyValue[n])
    rotation = np.array(defs[f"{name}_ROT"].keyValue[n], dtype=float)
    half = 0.5 * np.array(defs[f"{name}_SCALE"].keyValue[n])[1] * rotation_matrix(rotation) @ [0.0, 1.0, 0.0]
    return np.stack([centre - half, centre + half])


def test_slack_strings_are_grey_and_joints_at_a_stop_red(real):
    keys = sample(real, params=REAL)
    extras = keys.extras
    assert extras.strings is not None and extras.at_stop is not None and not extras.object
    assert 0 < np.count_nonzero(extras.taut == 0.0) < extras.taut.size and extras.at_stop.any()
    defs = defs_of(vrml(build(keys, REAL)))
    ends = string_ends(keys, REAL)
    for i in range(3):
        for j in range(2):
            name = f"S{i + 1}{j + 1}"
            colours = np.array(defs[f"{name}_COL"].keyValue)
            expected = np.where(extras.taut[i, j][:, None] != 0.0, TAUT_COLOUR, SLACK_COLOUR)
            np.testing.assert_allclose(colours, expected, atol=1e-6)
            for n in (0, len(keys.time) // 2, len(keys.time) - 1):  # the rod lies on the string (float32 reader)
                np.testing.assert_allclose(rod_ends(defs, name, n), ends[i, j, n], atol=2e-6)
    for j, link in enumerate(LINKS):
        colours = np.array(defs[f"{link}_STOP"].keyValue)
        expected = np.where(extras.at_stop[j][:, None], STOP_COLOUR, (0.25, 0.25, 0.25))  # else the joints' grey
        np.testing.assert_allclose(colours, expected, atol=1e-6)
    # the strings run from joint i of the active finger to joint i of the passive one, the pulleys apart
    joints = joint_points(keys, REAL)[:, :, 0]
    for i in range(3):
        for side, end in (("A", 0), ("P", 1)):
            gap = np.linalg.norm(ends[i, :, :, end, :2] - joints[LINKS.index(f"{side}{i + 1}"), None, :, :2], axis=-1)
            np.testing.assert_allclose(gap, 0.005, rtol=1e-9)  # r_pulley


def test_the_object_and_the_contact_forces(grasp):
    keys = sample(grasp, params=GRASP)
    extras = keys.extras
    assert extras.object == 1 and extras.touching.any() and extras.contact is not None
    start = np.array([-0.01, -0.075, 0.0])  # Finger.r_O's start: the result holds no r_O, the default is used
    np.testing.assert_allclose(extras.centre, np.broadcast_to(start, extras.centre.shape))
    scene = build(keys, GRASP)
    defs = defs_of(vrml(scene))
    assert defs["OBJECT"].children[0].children[0].geometry.radius == pytest.approx(0.02)
    assert "OBJECT_POS" not in defs  # a fixed object
    rows = np.searchsorted(grasp["time"], keys.time)
    for k in range(3):
        touching = extras.touching[k]
        scale = np.array(defs[f"F{k + 1}_SCALE"].keyValue)
        assert np.all(scale[~touching] == 0.0) and np.all(scale[touching, 0] == 1.0)
        for n in np.nonzero(touching)[0][::10]:
            tail, head = rod_ends(defs, f"F{k + 1}", n)
            point = [grasp[f"r_c_P[{k + 1},{c}]"][rows[n]] for c in (1, 2)]
            force = [grasp[f"F_cn_P[{k + 1},{c}]"][rows[n]] + grasp[f"F_ct_P[{k + 1},{c}]"][rows[n]] for c in (1, 2)]
            np.testing.assert_allclose(head[:2], point, atol=2e-6)  # the arrow ends at the contact point ...
            np.testing.assert_allclose(head[:2] - tail[:2], extras.contact_scale * np.array(force), atol=2e-6)  # F
    size = np.linalg.norm(extras.contact[..., 1, :] - extras.contact[..., 0, :], axis=-1)
    assert np.percentile(size[size > 0], 95) <= CONTACT_LENGTH * (1 + 1e-9)
    assert "cylinder sand; contact forces magenta" in scene.caption


@pytest.mark.slow
def test_the_extras_are_valid_x3d_and_vrml97(grasp, real):
    from x3d import x3d as X

    for result, p in ((grasp, GRASP), (real, REAL)):
        scene = build(sample(result, params=p), p)
        check_with_the_x3d_object_model(ET.fromstring(x3d(scene)).find("Scene"), X)
        routes = re.findall(r"^ROUTE (\w+)\.(\w+) TO (\w+)\.(\w+)$", vrml(scene), re.M)
        defs = defs_of(vrml(scene))
        assert all(r[0] in defs or r[0] == "CLOCK" for r in routes) and all(r[2] in defs for r in routes)
    plate = FingerParams(object=3, phi_O=np.pi / 2)
    scene = build(sample(grasp, params=plate), plate)
    assert "Box" in x3d(scene) and "the plate sand" in scene.caption


@pytest.mark.slow
def test_the_gif_shows_strings_stops_the_object_and_the_forces(real, grasp):
    for result, p, colours in (
        (real, REAL, (TAUT_COLOUR, SLACK_COLOUR, STOP_COLOUR)),
        (grasp, GRASP, (OBJECT_COLOUR, CONTACT_COLOUR)),
    ):
        keys = sample(result, rate=5.0, params=p)
        fig, draw = gif_frames(keys, p)
        seen = {c: 0 for c in colours}
        for n in range(len(keys.time)):
            draw(n)
            fig.canvas.draw()
            image = np.asarray(fig.canvas.buffer_rgba())[..., :3].astype(int)
            for c in colours:
                seen[c] += np.count_nonzero(np.all(np.abs(image - 255 * np.array(c)) < 10, axis=-1))  # not the plate
        assert all(v > 20 for v in seen.values()), seen
        check_all(fig)
        assert min(fig.bbox.width, fig.bbox.height) >= GIF_SIDE and text_px(fig) >= TEXT_PX, (fig.bbox, text_px(fig))
        plots.pyplot().close(fig)


@pytest.mark.skipif(
    not CHROMIUM.exists(), reason="needs Debian's chromium at /usr/bin/chromium (apt-get install -y chromium)"
)
@pytest.mark.slow
def test_the_page_shows_the_object_and_the_contact_forces(grasp, viewer, tmp_path):
    out = tmp_path / "grasp"
    export_all(grasp, out, params=GRASP, viewer_dir=viewer)
    image = screenshot(out / "finger.html", 1.8, tmp_path)
    sand = np.all(np.abs(image - np.array([236, 224, 196])) < 40, axis=-1)  # OBJECT_COLOUR, lit
    magenta = (image[..., 0] > 150) & (image[..., 1] < 80) & (image[..., 2] > 120)
    assert sand.sum() > 1000 and magenta.sum() > 30, (sand.sum(), magenta.sum())


@pytest.mark.slow
def test_command_line_takes_the_parameters_the_result_does_not_hold(grasp, viewer, tmp_path, capsys):
    csv = tmp_path / "result.csv"
    results.write_csv(grasp[:501], csv)
    out = tmp_path / "anim"
    assert (
        main(
            [
                "animate",
                str(csv),
                "--out",
                str(out),
                "--parameters",
                "object",
                "1",
                "R_O",
                "0.02",
                "--viewer-dir",
                str(viewer),
            ]
        )
        == 0
    )
    text = (out / "finger.wrl").read_text()
    assert "DEF OBJECT Transform" in text and "DEF F1 Transform" in text
    assert main(["animate", str(csv), "--out", str(out)]) == 0  # without them: no object (the CSV holds none)
    assert "OBJECT" not in (out / "finger.wrl").read_text()
    capsys.readouterr()
    for words, message in (
        (["objet", "1"], "did you mean object"),
        (["R_O", "x"], "not a number"),
        (["R_O"], "pairs"),
        (["R_O", "-1"], "must be > 0"),
        (["one_way", "2"], "Boolean"),
    ):
        assert main(["animate", str(csv), "--out", str(out), "--parameters", *words]) == 2
        err = capsys.readouterr().err
        assert message in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.slow
def test_command_line_animates_parquet_and_names_what_a_file_lacks(paper, viewer, tmp_path, capsys):
    """`finger-fmu animate` takes a Parquet result as it takes a CSV one; a file that is not a result, or a
    result without the pose columns or a time span, is one line and exit code 2, and writes nothing."""
    results.write_parquet(paper[:301], tmp_path / "r.parquet")
    results.write_csv(paper[:301], tmp_path / "r.csv")
    for name in ("r.parquet", "r.csv"):
        out = tmp_path / name.replace(".", "_")
        assert main(["animate", str(tmp_path / name), "--out", str(out), "--viewer-dir", str(viewer)]) == 0
    assert (tmp_path / "r_parquet" / "finger.x3d").read_text() == (tmp_path / "r_csv" / "finger.x3d").read_text()
    capsys.readouterr()
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "empty.csv").write_text("")
    (bad / "junk.parquet").write_bytes(b"PAR1 not a parquet file")
    (bad / "other.csv").write_text("time,x\n0,1\n1,2\n")
    results.write_csv(paper[:1], bad / "one_row.csv")
    for name, message in (
        ("empty.csv", "not a result file"),
        ("junk.parquet", "not a result file"),
        ("other.csv", "has no r_A[1,1], r_A[1,2], r_A[1,3] ..."),
        ("one_row.csv", "must span a positive time"),
    ):
        assert main(["animate", str(bad / name), "--out", str(tmp_path / "none")]) == 2
        err = capsys.readouterr().err
        assert message in err and len(err.strip().splitlines()) == 1 and name in err, err
    assert not (tmp_path / "none").exists()


def test_the_animation_reads_results_and_tables_only():
    """Nothing of finger_fmu.animation imports the compiled model (a binding) or an FMU host, also while it draws
    a result with an object (whose start it takes from the tables, not from the model)."""
    import subprocess
    import sys

    probe = """
import sys
import numpy as np
from finger_fmu.animation import sample
from finger_fmu.animation.keys import pose_columns
from finger_fmu.models.finger.tables import FingerParams
result = {n: np.zeros(2) for n in pose_columns()}
result["time"] = np.array([0.0, 1.0])
result.update({n: np.ones(2) for n in pose_columns() if n.startswith("rot_") and n.endswith(",3]")})
assert sample(result, params=FingerParams(object=1, R_O=0.02)).extras.object == 1
print(" ".join(sorted(m for m in sys.modules if m.endswith((".binding", ".pair", ".slave", "_finger"))
                      or m.split(".")[0] in ("fmpy", "pythonfmu"))))
"""
    loaded = subprocess.run([sys.executable, "-c", probe], check=True, capture_output=True, text=True).stdout.split()
    assert loaded == []
