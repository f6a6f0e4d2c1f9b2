"""render(outputs=("depth",)): eye-space depth along the view axis, NaN for background.

A scene written here: one box, faces parallel to the image plane, the camera on the z axis
looking down -z from (0, 0, 10). The box's front face lies in the plane z = cz + s/2, so
every pixel whose centre sees that face has depth exactly d = 10 - cz - s/2: the depth is
along the view axis, the same across the face even off the axis (where the distance to the
eye is not). A pixel centre's ray: NDC x = 2 (i + 0.5) / W - 1, y = 1 - 2 (j + 0.5) / H (top
row first); at depth d it meets the plane at X = x d tan(fovy/2) W/H, Y = y d tan(fovy/2)
(orthographic: X = x (height/2) W/H, Y = y height/2, whatever d). Pixels a whole pixel inside
the face must have depth d; pixels a whole pixel outside every corner's projection must be
NaN. Then the whole array is compared with the CLI's --output-depth PNG, decoded by ffmpeg,
within its quantisation: z = near + v (far - near) / 65535 is within half a step.
"""

import math

import numpy as np
import pytest

from conftest import SCENES, box_scene, cli_capture, write_scene

W, H = 96, 64
EYE_Z = 10.0

CASES = {
    # name: (centre, size, camera fields besides eye/center/up)
    "on_axis": ((0.0, 0.0, 0.0), 2.0, {"fovy": 30, "near": 1, "far": 20}),
    "on_axis_far": ((0.0, 0.0, -6.0), 3.0, {"fovy": 30, "near": 0.5, "far": 50}),
    "off_axis": ((1.5, -1.0, 2.0), 1.5, {"fovy": 30, "near": 1, "far": 20}),
    "wide_near": ((-0.25, 0.5, 6.5), 1.0, {"fovy": 60, "near": 0.1, "far": 100}),
    "orthographic": ((0.5, 0.5, -2.0), 2.0, {"projection": "orthographic", "height": 6, "near": 1, "far": 30}),
}


def pixel_rays():
    x = 2 * (np.arange(W) + 0.5) / W - 1
    y = 1 - 2 * (np.arange(H) + 0.5) / H
    return np.meshgrid(x, y)  # (H, W) each


def expected_masks(centre, size, camera):
    """(on_face, off_box, d): pixels surely on the front face, pixels surely background."""
    cx, cy, cz = centre
    half = size / 2
    d = EYE_Z - cz - half
    nx, ny = pixel_rays()
    aspect = W / H
    if camera.get("projection") == "orthographic":
        sy = lambda depth: camera["height"] / 2  # noqa: E731  world units per NDC unit, vertically
    else:
        t = math.tan(math.radians(camera["fovy"]) / 2)
        sy = lambda depth: depth * t  # noqa: E731
    # On the face, a pixel (2/H NDC units, i.e. 2 sy / H world units) inside each edge.
    px = 2 * sy(d) / H
    X, Y = nx * sy(d) * aspect, ny * sy(d)
    on_face = (np.abs(X - cx) < half - px) & (np.abs(Y - cy) < half - px)
    # Background: a pixel outside the NDC bounding box of the eight corners' projections.
    corners = [(cx + a * half, cy + b * half, cz + c * half) for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]
    ndc = [(x / (sy(EYE_Z - z) * aspect), y / sy(EYE_Z - z)) for x, y, z in corners]
    lo_x, hi_x = min(p[0] for p in ndc), max(p[0] for p in ndc)
    lo_y, hi_y = min(p[1] for p in ndc), max(p[1] for p in ndc)
    mx, my = 2.0 / W, 2.0 / H
    off_box = (nx < lo_x - mx) | (nx > hi_x + mx) | (ny < lo_y - my) | (ny > hi_y + my)
    return on_face, off_box, d


def write_box(tmp_path, centre, size, camera):
    cam = dict({"eye": [0, 0, EYE_Z], "center": [0, 0, 0], "up": [0, 1, 0]}, **camera)
    return write_scene(tmp_path, "box.json", box_scene([{"name": "box", "center": centre,
                                                         "size": (size, size, size)}], camera=cam))


def assert_depth_matches_cli_png(depth, cli):
    raw, near, far = cli["depth_raw"], cli["near"], cli["far"]
    background = raw == 65535
    nan = np.isnan(depth)
    assert np.array_equal(nan, background), (
        "%d pixels NaN in render() but drawn in the CLI's depth PNG, %d the other way" % (
            np.sum(nan & ~background), np.sum(~nan & background)))
    z = near + raw[~background].astype(np.float64) * (far - near) / 65535
    step = (far - near) / 65535
    worst = float(np.max(np.abs(depth[~background].astype(np.float64) - z))) if z.size else 0.0
    # half a quantisation step, plus float32's rounding of z itself
    assert worst <= 0.5 * step + 2e-7 * far, "depth differs from the PNG's by %g (half a step: %g)" % (worst, step / 2)


@pytest.mark.parametrize("case", sorted(CASES))
def test_face_on_box_depth(vk, renderer_for, tmp_path, case):
    centre, size, camera = CASES[case]
    path = write_box(tmp_path, centre, size, camera)
    on_face, off_box, d = expected_masks(centre, size, camera)
    assert on_face.sum() > 20 and off_box.sum() > 20, "the case does not test much: fix the geometry"
    result = renderer_for(W, H).render(vk.load(str(path)), outputs=("depth",))
    depth = result["depth"]
    assert depth.dtype == np.float32 and depth.shape == (H, W)
    face = depth[on_face]
    # float32 holds 9.0 to 1e-6; 1e-4 allows a depth rebuilt from a 32-bit depth buffer
    assert np.all(np.abs(face - d) < 1e-4), "front face depth %s .. %s, expected %r" % (
        np.nanmin(face), np.nanmax(face), d)
    assert np.all(np.isnan(depth[off_box])), "%d background pixels are not NaN (values %s)" % (
        np.sum(~np.isnan(depth[off_box])), depth[off_box][~np.isnan(depth[off_box])][:5])
    # and no depth anywhere outside [near, far], nearer than the face or farther than the back
    drawn = depth[~np.isnan(depth)]
    assert np.all(drawn > d - 1e-4) and np.all(drawn < d + size + 1e-4), (drawn.min(), drawn.max())
    cli = cli_capture(path, tmp_path, W, H, depth=True)
    assert_depth_matches_cli_png(depth, cli)


def test_face_on_box_depth_camera_override(vk, renderer_for, tmp_path):
    # The eye moved by camera=: the closed form follows the override, not the file's eye.
    path = write_box(tmp_path, (0.0, 0.0, 0.0), 2.0, {"fovy": 30, "near": 1, "far": 40})
    result = renderer_for(W, H).render(vk.load(str(path)), camera={"eye": (0, 0, 25.0)}, outputs=("depth",))
    depth = result["depth"]
    centre = depth[H // 2 - 2:H // 2 + 2, W // 2 - 2:W // 2 + 2]
    assert np.all(np.abs(centre - 24.0) < 1e-4), centre
    assert np.isnan(depth[0, 0]) and np.isnan(depth[-1, -1])
    cli = cli_capture(path, tmp_path, W, H, depth=True, camera={"eye": (0, 0, 25.0)})
    assert_depth_matches_cli_png(depth, cli)


def test_depth_samples_4_is_the_pixel_centre(vk, renderer_for, tmp_path):
    # Multisampled colour, but depth from one sample at the pixel centre (docs/cli.md).
    centre, size, camera = CASES["off_axis"]
    path = write_box(tmp_path, centre, size, camera)
    on_face, off_box, d = expected_masks(centre, size, camera)
    depth = renderer_for(W, H, 4).render(vk.load(str(path)), outputs=("depth",))["depth"]
    assert np.all(np.abs(depth[on_face] - d) < 1e-4)
    assert np.all(np.isnan(depth[off_box]))
    cli = cli_capture(path, tmp_path, W, H, depth=True, samples=4)
    assert_depth_matches_cli_png(depth, cli)


@pytest.mark.parametrize("name", ["robot_arm.json", "human_figure.json"])
def test_lecture_scene_depth_equals_cli_png(vk, renderer_for, tmp_path, name):
    result = renderer_for(W, H).render(vk.load(str(SCENES / name)), outputs=("depth",), set=None)
    cli = cli_capture(SCENES / name, tmp_path, W, H, depth=True)
    assert_depth_matches_cli_png(result["depth"], cli)
