"""Bad arguments raise TypeError (wrong type) or ValueError (bad value) naming the argument.

The contract's examples: `ValueError: width: must be a positive integer, got -3`,
`ValueError: set: no parameter "gamma"; the scene has theta, phi, psi`. So the message
names the argument (at its start, as those do). Where the contract leaves the class open
(a set= value of the wrong type, a camera vector of the wrong length) either is accepted,
but something must be raised and it must name the argument.
"""

import re

import pytest

from conftest import SCENES

W, H = 48, 32
ROBOT = SCENES / "robot_arm.json"


def assert_names(info, *names):
    """The message starts with the argument's name (or, for a dict argument, with the key's)."""
    message = str(info.value)
    assert message.startswith(names), "%s: %r does not start with the argument's name (%s)" % (
        type(info.value).__name__, message, " or ".join(names))


@pytest.fixture
def scene(vk):
    return vk.load(str(ROBOT))


@pytest.fixture
def r(renderer_for):
    return renderer_for(W, H)


@pytest.mark.parametrize("width,height,name", [(-3, 32, "width"), (0, 32, "width"), (48, -1, "height"),
                                                (48, 0, "height")])
def test_renderer_bad_size(vk, width, height, name):
    with pytest.raises(ValueError) as info:
        vk.Renderer(width, height)
    assert_names(info, name)
    assert str(width if name == "width" else height) in str(info.value)


def test_renderer_negative_width_message(vk):
    with pytest.raises(ValueError) as info:
        vk.Renderer(-3, 32)
    # the contract's example, `width: must be a positive integer, got -3`, may say more between
    assert re.match(r"width: must be a positive integer\b.*, got -3$", str(info.value)), str(info.value)


@pytest.mark.parametrize("value", ["4", 4.0])
def test_renderer_samples_wrong_type(vk, value):
    with pytest.raises(TypeError) as info:
        vk.Renderer(W, H, samples=value)
    assert_names(info, "samples")


def test_renderer_width_wrong_type(vk):
    with pytest.raises(TypeError) as info:
        vk.Renderer("64", H)
    assert_names(info, "width")


@pytest.mark.parametrize("samples", [0, -4])
def test_renderer_samples_bad_value(vk, samples):
    with pytest.raises(ValueError) as info:
        vk.Renderer(W, H, samples=samples)
    assert_names(info, "samples")


def test_renderer_samples_unsupported(vk):
    # lavapipe offers 1 and 4; the CLI: `--samples 3: not supported by llvmpipe ... (supported: 1, 4)`
    with pytest.raises((ValueError, vk.Error)) as info:
        vk.Renderer(W, H, samples=3)
    assert_names(info, "samples")
    assert "1, 4" in str(info.value)


def test_set_unknown_parameter(r, scene):
    with pytest.raises(ValueError) as info:
        r.render(scene, set={"gamma": 3.0})
    assert_names(info, "set")
    assert '"gamma"' in str(info.value)
    assert "theta, phi, psi" in str(info.value)  # the contract's example lists the scene's parameters


def test_set_value_not_a_number(r, scene):
    with pytest.raises((TypeError, ValueError)) as info:
        r.render(scene, set={"theta": "x"})
    assert_names(info, "set")
    assert "theta" in str(info.value)


@pytest.mark.parametrize("value", [float("nan"), float("inf")])
def test_set_value_not_finite(r, scene, value):
    # the CLI: `--set theta=nan: the value must be a finite number`
    with pytest.raises(ValueError) as info:
        r.render(scene, set={"theta": value})
    assert_names(info, "set")


def test_set_not_a_dict(r, scene):
    with pytest.raises(TypeError) as info:
        r.render(scene, set=[("theta", 3.0)])
    assert_names(info, "set")


@pytest.mark.parametrize("keyword,value", [("shading", "nope"), ("interpolation", "smooth"), ("term", "glow"),
                                           ("color", "gamma")])
def test_unknown_word(r, scene, keyword, value):
    with pytest.raises(ValueError) as info:
        r.render(scene, **{keyword: value})
    assert_names(info, keyword)
    assert value in str(info.value)


def test_shading_wrong_type(r, scene):
    with pytest.raises(TypeError) as info:
        r.render(scene, shading=3)
    assert_names(info, "shading")


@pytest.mark.parametrize("outputs", [("colour",), ("color", "normals"), ()])
def test_outputs_bad_value(r, scene, outputs):
    with pytest.raises(ValueError) as info:
        r.render(scene, outputs=outputs)
    assert_names(info, "outputs")


def test_outputs_unknown_word_named(r, scene):
    with pytest.raises(ValueError) as info:
        r.render(scene, outputs=("colour",))
    assert "colour" in str(info.value)


def test_outputs_wrong_type(r, scene):
    with pytest.raises(TypeError) as info:
        r.render(scene, outputs=42)
    assert_names(info, "outputs")


@pytest.mark.parametrize("camera", [{"eye": (1, 2)}, {"eye": (1, 2, 3, 4)}, {"center": ("a", 0, 0)}])
def test_camera_bad_vector(r, scene, camera):
    with pytest.raises((TypeError, ValueError)) as info:
        r.render(scene, camera=camera)
    assert_names(info, "camera", *camera)


def test_camera_unknown_key(r, scene):
    with pytest.raises(ValueError) as info:
        r.render(scene, camera={"position": (0, 0, 5)})
    assert_names(info, "camera")
    assert "position" in str(info.value)


def test_camera_fovy_with_ortho(vk, r, scene):
    # the CLI: `--fovy and --ortho: an orthographic view has no field of view (--ortho gives its height)`
    with pytest.raises((ValueError, vk.Error)) as info:
        r.render(scene, camera={"ortho": 8.0, "fovy": 30.0})
    assert_names(info, "camera", "fovy", "ortho")


def test_camera_eye_equals_center(vk, r, scene):
    # the CLI: `--eye/--center: the eye must differ from the centre`
    with pytest.raises((ValueError, vk.Error)) as info:
        r.render(scene, camera={"eye": (0, 2, 0), "center": (0, 2, 0)})
    assert_names(info, "camera", "eye")


def test_render_scene_wrong_type(r):
    with pytest.raises(TypeError):
        r.render(str(ROBOT))


def test_render_unknown_keyword(r, scene):
    with pytest.raises(TypeError):
        r.render(scene, shadows=True)


@pytest.mark.parametrize("x,y", [(-1, 0), (W, 0), (0, H)])
def test_probe_outside_the_image(r, scene, x, y):
    r.render(scene)
    with pytest.raises(ValueError) as info:
        r.probe(x, y)
    # the CLI: `--pixel 640,3: outside the 640x360 image (X 0..639, Y 0..359)`; a negative
    # coordinate may be refused as such, naming it
    if x < 0:
        assert_names(info, "x", "probe")
    else:
        assert "%dx%d" % (W, H) in str(info.value)


def test_frames_bad_sweep(r, scene):
    with pytest.raises(ValueError) as info:
        list(r.frames(scene, sweep={"theta": (0.0, 90.0, 0)}))  # COUNT >= 1
    assert_names(info, "sweep")
    with pytest.raises(ValueError) as info:
        list(r.frames(scene, sweep={"gamma": (0.0, 1.0, 2)}))
    assert_names(info, "sweep")


@pytest.mark.parametrize("shard", [(2, 2), (-1, 3), (0, 0)])
def test_frames_bad_shard(r, scene, shard):
    # 0 <= I < N
    with pytest.raises(ValueError) as info:
        list(r.frames(scene, sweep={"theta": (0.0, 90.0, 3)}, shard=shard))
    assert_names(info, "shard")


def test_frames_bad_params(r, scene):
    with pytest.raises(ValueError) as info:
        list(r.frames(scene, params=[{"theta": 1.0}, {"nope": 2.0}]))
    assert_names(info, "params")


def test_time_not_a_number(r, scene):
    with pytest.raises(TypeError) as info:
        r.render(scene, time="1.5")
    assert_names(info, "time")


def test_compare_different_sizes(vk):
    import numpy as np
    with pytest.raises(ValueError):
        vk.compare(np.zeros((4, 4, 4), np.uint8), np.zeros((4, 5, 4), np.uint8))
