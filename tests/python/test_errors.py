"""Each error class raises with the message the CLI prints for the same input.

The expected text is what `vkphong capture` prints after "vkphong: error: " for the same
file or option, run here, with the option names shown as the Python keywords as the
contract says (`device "x"` where the CLI says `--device "x"`, `animation 3` for
`--animation 3`, `gltf_camera 2` for `--gltf-camera 2`).
"""

import re

import pytest

from conftest import DATA_DIR, SCENES, cli, cli_error_message, cli_capture, assert_same_image

W, H = 64, 48
ROBOT = SCENES / "robot_arm.json"

OPTION_KEYWORDS = {"--set": "set", "--device": "device", "--animation": "animation",
                   "--gltf-camera": "gltf_camera", "--frag": "frag", "--vert": "vert",
                   "--time": "time", "--samples": "samples"}


def pythonised(message):
    return re.sub(r"--[a-z][a-z-]*", lambda m: OPTION_KEYWORDS.get(m.group(0), m.group(0)), message)


def cli_message(*args):
    proc = cli(*args, check=False)
    assert proc.returncode != 0, "the CLI accepted %s" % (args,)
    return pythonised(cli_error_message(proc))


def cli_capture_message(tmp_path, scene, *options):
    return cli_message("capture", scene, "-o", tmp_path / "x.png", "--width", W, "--height", H, *options)


def test_error_classes(vk):
    assert issubclass(vk.Error, Exception)
    for name in ("SceneError", "ShaderError", "DeviceError", "ValidationError"):
        cls = getattr(vk, name)
        assert issubclass(cls, vk.Error), name
        assert cls is not vk.Error
    assert not issubclass(vk.SceneError, vk.ShaderError) and not issubclass(vk.ShaderError, vk.SceneError)


SCENE_FILES = {
    "syntax": ("broken.json", '{"format": "vkphong-scene/1", "camera": \n'),
    "missing_height": ("ortho.json",
                       '{"format": "vkphong-scene/1", "camera": {"eye": [0,0,10], "center": [0,0,0], '
                       '"up": [0,1,0], "projection": "orthographic"}, "root": {"name": "world"}}\n'),
    "unknown_material": ("badmat.json",
                         '{"format": "vkphong-scene/1", "camera": {"eye": [0,0,10], "center": [0,0,0], '
                         '"up": [0,1,0]}, "materials": {"m": {"kd": [1,1,1]}}, "root": {"name": "world", '
                         '"geometry": [{"mesh": "box", "material": "nope"}]}}\n'),
    # a file the scene names that is not there
    "missing_obj": ("missobj.json",
                    '{"format": "vkphong-scene/1", "camera": {"eye": [0,0,10], "center": [0,0,0], '
                    '"up": [0,1,0]}, "materials": {"m": {"kd": [1,1,1]}}, "root": {"name": "world", '
                    '"geometry": [{"mesh": {"obj": "meshes/nope.obj"}, "material": "m"}]}}\n'),
    "missing_import": ("missimport.json",
                       '{"format": "vkphong-scene/1", "camera": {"eye": [0,0,10], "center": [0,0,0], '
                       '"up": [0,1,0]}, "root": {"name": "world", "children": [{"name": "m", "import": "gone.glb"}]}}\n'),
    # model files given directly
    "broken_gltf": ("broken.gltf", '{"asset": {"version": "2.0"}, "meshes": [\n'),
    "bad_obj_index": ("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"),
}


@pytest.mark.parametrize("case", sorted(SCENE_FILES))
def test_scene_error_message(vk, tmp_path, case):
    name, text = SCENE_FILES[case]
    path = tmp_path / name
    path.write_text(text)
    expected = cli_capture_message(tmp_path, path)
    with pytest.raises(vk.SceneError) as info:
        vk.load(str(path))
    assert isinstance(info.value, vk.Error)
    assert str(info.value) == expected


def test_scene_error_missing_scene_file(vk, tmp_path):
    # The CLI's option parser refuses a missing SCENE ("scene: File does not exist: PATH (see
    # vkphong --help)"); the module has no option parser, so only the substance must agree.
    path = tmp_path / "nonexistent.json"
    proc = cli("capture", path, "-o", tmp_path / "x.png", check=False)
    assert proc.returncode == 2
    assert "File does not exist: %s" % path in cli_error_message(proc)
    with pytest.raises(vk.SceneError) as info:
        vk.load(str(path))
    assert str(path) in str(info.value), str(info.value)
    assert "does not exist" in str(info.value) or "No such file" in str(info.value), str(info.value)


def test_scene_error_animation_out_of_range(vk, tmp_path):
    path = DATA_DIR / "gltf" / "animated.gltf"
    expected = cli_capture_message(tmp_path, path, "--animation", "3")
    assert expected.startswith("animation 3: ")
    with pytest.raises((vk.SceneError, ValueError)) as info:
        vk.load(str(path), animation=3)
    assert str(info.value) == expected


def test_scene_error_gltf_camera_out_of_range(vk, tmp_path):
    path = DATA_DIR / "gltf" / "animated.gltf"
    expected = cli_capture_message(tmp_path, path, "--gltf-camera", "2")
    with pytest.raises((vk.SceneError, ValueError)) as info:
        vk.load(str(path), gltf_camera=2)
    assert str(info.value) == expected


SHADERS = {
    "frag_undeclared": ("frag", "bad.frag",
                        "#version 460\nlayout(location = 0) out vec4 c;\nvoid main() { c = nope; }\n"),
    "frag_no_version": ("frag", "old.frag", "void main() { oops }\n"),
    "vert_undeclared": ("vert", "bad.vert", "#version 460\nvoid main() { gl_Position = vec4(undefined_thing); }\n"),
}


@pytest.mark.parametrize("case", sorted(SHADERS))
def test_shader_error_message(vk, renderer_for, tmp_path, case):
    keyword, name, text = SHADERS[case]
    path = tmp_path / name
    path.write_text(text)
    expected = cli_capture_message(tmp_path, ROBOT, "--" + keyword, path)
    scene = vk.load(str(ROBOT))
    r = renderer_for(W, H)
    with pytest.raises(vk.ShaderError) as info:
        r.render(scene, **{keyword: str(path)})
    assert isinstance(info.value, vk.Error)
    assert str(info.value) == expected  # all of it: glslang's message may be several lines
    # the renderer is still usable after the failure
    good = r.render(scene)
    assert_same_image(good["color"], cli_capture(ROBOT, tmp_path, W, H)["color"], "render after a ShaderError")


def test_shader_error_in_frames(vk, renderer_for, tmp_path):
    path = tmp_path / "bad.frag"
    path.write_text(SHADERS["frag_undeclared"][2])
    expected = cli_capture_message(tmp_path, ROBOT, "--frag", path)
    scene = vk.load(str(ROBOT))
    with pytest.raises(vk.ShaderError) as info:
        list(renderer_for(W, H).frames(scene, sweep={"theta": (0.0, 10.0, 2)}, frag=str(path)))
    assert str(info.value) == expected


@pytest.mark.parametrize("device", ["no such gpu", "radv", "7"])
def test_device_error_message(vk, tmp_path, device):
    expected = cli_capture_message(tmp_path, ROBOT, "--device", str(device))
    with pytest.raises(vk.DeviceError) as info:
        vk.Renderer(W, H, device=device)
    assert isinstance(info.value, vk.Error)
    assert str(info.value) == expected


def test_device_by_name_and_index_work(vk, renderer_for, tmp_path):
    # the counterpart of the above: the device the CLI finds by name or index is found
    scene = vk.load(str(ROBOT))
    expected = cli_capture(ROBOT, tmp_path, W, H)["color"]
    for device in ("llvmpipe", "0", "LLVMPIPE"):
        r = vk.Renderer(W, H, device=device)
        assert "llvmpipe" in r.device_name
        assert_same_image(r.render(scene)["color"], expected, "device=%r" % (device,))


def test_device_index_as_int(vk, renderer_for, tmp_path):
    # `--device N|NAME`: an index as a Python int picks the device as "N" does, and one out
    # of range raises the CLI's message for --device N
    scene = vk.load(str(ROBOT))
    r = vk.Renderer(W, H, device=0)
    assert_same_image(r.render(scene)["color"], cli_capture(ROBOT, tmp_path, W, H)["color"], "device=0")
    expected = cli_capture_message(tmp_path, ROBOT, "--device", "7")
    with pytest.raises(vk.DeviceError) as info:
        vk.Renderer(W, H, device=7)
    assert str(info.value) == expected
