"""Renderer.render equals `vkphong capture` of the same options, pixel for pixel.

Each case is one set of render() keywords; cli_options() turns the same keywords into the
capture options (--set, --eye..., --shading...), so the two sides cannot drift apart. The
CLI's PNG is decoded by ffmpeg. The images are not square (96x64) so that a transposed or
flipped array cannot pass.
"""

from pathlib import Path

import pytest

from conftest import ASSIMP_MODELS, DATA_DIR, SCENES, SHADERS, assert_same_image, cli_capture

W, H = 96, 64

LECTURE_SCENES = sorted(p.name for p in SCENES.glob("*.json"))


def check_render_equals_capture(vk, renderer_for, out_dir, path, width=W, height=H, samples=1,
                                load=None, **options):
    load = load or {}
    scene = vk.load(str(path), **load)
    r = renderer_for(width, height, samples)
    arrays = r.render(scene, **options)
    cli_opts = dict(options, **load)
    if samples != 1:
        cli_opts["samples"] = samples
    expected = cli_capture(path, out_dir, width, height, **cli_opts)
    assert_same_image(arrays["color"], expected["color"], "render(%s, %s)" % (Path(path).name, options))


def test_lecture_scenes_exist():
    # The suite below must cover the lecture's scenes; fail if the folder moved or emptied.
    for name in ("connecting_primitives.json", "human_figure.json", "robot_arm.json"):
        assert name in LECTURE_SCENES


@pytest.mark.parametrize("name", LECTURE_SCENES)
def test_scene_default(vk, renderer_for, out_dir, name):
    check_render_equals_capture(vk, renderer_for, out_dir, SCENES / name)


POSE_CASES = {
    # --set, two parameters, one of them clamped (theta=200 renders as 180, with a note)
    "robot_arm_set": ("robot_arm.json", dict(set={"theta": 60.0, "psi": -90})),
    "robot_arm_set_clamped": ("robot_arm.json", dict(set={"theta": 200.0, "h2": 0.75})),
    "connecting_set": ("connecting_primitives.json", dict(set={"h": 2.25, "bend": 45})),
    "human_set": ("human_figure.json", dict(set={"left_elbow": 120, "right_knee": 90.5, "neck": -30})),
    # camera overrides: every field, negative components, an orthographic view, --fit
    "robot_arm_camera": ("robot_arm.json", dict(camera={"eye": (-7.5, 3.0, 6.25), "center": (0, 1.5, -0.5),
                                                        "up": (0, 1, 0), "fovy": 55.0})),
    "robot_arm_eye_only": ("robot_arm.json", dict(camera={"eye": (0.0, 9.0, 0.5)})),
    "robot_arm_ortho": ("robot_arm.json", dict(camera={"eye": (0, 2, 10), "center": (0, 2, 0), "ortho": 8.0})),
    "robot_arm_fit": ("robot_arm.json", dict(fit=True)),
    "human_fit_camera": ("human_figure.json", dict(camera={"eye": (-4, 2, 8)}, fit=True, set={"neck": 50})),
}
SHADING_CASES = {
    # shading, interpolation and term
    "gallery_phong": ("phong_gallery.json", dict(shading="phong")),
    "gallery_blinn_gouraud": ("phong_gallery.json", dict(shading="blinn", interpolation="gouraud")),
    "gallery_phong_flat": ("phong_gallery.json", dict(shading="phong", interpolation="flat")),
    "gallery_term_specular": ("phong_gallery.json", dict(shading="blinn", term="specular")),
    "gallery_term_ambient": ("phong_gallery.json", dict(term="ambient")),
    "gallery_emissive": ("phong_gallery.json", dict(shading="emissive")),
    "falloff_ambient_flat": ("point_falloff.json", dict(shading="ambient", interpolation="flat")),
    "lamp_phong_diffuse_term": ("robot_arm_lamp.json", dict(shading="phong", term="diffuse")),
    # colour encoding
    "robot_arm_srgb": ("robot_arm.json", dict(color="srgb")),
    # animation time, and time under --set (set wins over the track)
    "animated_time": ("robot_arm_animated.json", dict(time=1.5)),
    "animated_time_set": ("robot_arm_animated.json", dict(time=6.25, set={"phi": -10})),
    # a custom fragment shader (the template: what diffuse draws, through --frag)
    "robot_arm_template_frag": ("robot_arm.json", dict(frag=str(SHADERS / "template.frag"))),
    "robot_arm_template_vert_frag": ("robot_arm.json", dict(vert=str(SHADERS / "template.vert"),
                                                            frag=str(SHADERS / "template.frag"))),
}


@pytest.mark.parametrize("case", sorted(POSE_CASES))
def test_scene_set_and_camera(vk, renderer_for, out_dir, case):
    name, options = POSE_CASES[case]
    check_render_equals_capture(vk, renderer_for, out_dir, SCENES / name, **options)


@pytest.mark.parametrize("case", sorted(SHADING_CASES))
def test_scene_shading_time_shaders(vk, renderer_for, out_dir, case):
    name, options = SHADING_CASES[case]
    check_render_equals_capture(vk, renderer_for, out_dir, SCENES / name, **options)


def test_samples_4(vk, renderer_for, out_dir):
    # Multisampling resolved before readback: the resolve must be the CLI's, byte for byte.
    check_render_equals_capture(vk, renderer_for, out_dir, SCENES / "robot_arm.json", samples=4,
                                set={"theta": 75})


def test_samples_4_model(vk, renderer_for, out_dir):
    check_render_equals_capture(vk, renderer_for, out_dir, DATA_DIR / "gltf" / "hierarchy.gltf", samples=4)


REPO_MODELS = {
    # glTF and OBJ files of this repository's test data, loaded directly (no scene file)
    "gltf_hierarchy": (DATA_DIR / "gltf" / "hierarchy.gltf", {}, {}),
    "gltf_hierarchy_camera": (DATA_DIR / "gltf" / "hierarchy.gltf", {"gltf_camera": 0}, {}),
    "gltf_textured_quad": (DATA_DIR / "gltf" / "textured_quad.gltf", {}, {}),
    "gltf_animated_time": (DATA_DIR / "gltf" / "animated.gltf", {}, {"time": 0.75}),
    "gltf_animated_second": (DATA_DIR / "gltf" / "animated.gltf", {"animation": 1}, {"time": 1.25}),
    "glb_cube_camera": (DATA_DIR / "gltf" / "cube.glb", {}, {"camera": {"eye": (2.0, -1.5, 3.0)}}),
    "obj_two_materials": (DATA_DIR / "obj" / "two_materials.obj", {}, {}),
    "obj_textured_linear": (DATA_DIR / "obj" / "textured.obj", {}, {"color": "linear"}),
}
ASSIMP_MODEL_FILES = {
    # third-party models: Debian's assimp-testmodels
    "assimp_box_textured_gltf": (ASSIMP_MODELS / "glTF2" / "BoxTextured-glTF" / "BoxTextured.gltf", {}, {}),
    "assimp_engine_glb": (ASSIMP_MODELS / "glTF2" / "2CylinderEngine-glTF-Binary" / "2CylinderEngine.glb",
                          {}, {"shading": "phong"}),
    "assimp_spider_obj": (ASSIMP_MODELS / "OBJ" / "spider.obj", {}, {}),
}


@pytest.mark.parametrize("case", sorted(REPO_MODELS))
def test_model_file(vk, renderer_for, out_dir, case):
    path, load, options = REPO_MODELS[case]
    assert path.is_file(), "%s is missing (tests/data)" % path
    check_render_equals_capture(vk, renderer_for, out_dir, path, load=load, **options)


@pytest.mark.parametrize("case", sorted(ASSIMP_MODEL_FILES))
def test_assimp_model_file(vk, renderer_for, out_dir, case):
    path, load, options = ASSIMP_MODEL_FILES[case]
    assert path.is_file(), "%s is missing (assimp-testmodels or tests/data)" % path
    check_render_equals_capture(vk, renderer_for, out_dir, path, load=load, **options)


def test_larger_image(vk, renderer_for, out_dir):
    # One image at the CLI's default aspect and a size with odd dimensions (row padding).
    check_render_equals_capture(vk, renderer_for, out_dir, SCENES / "human_figure.json", width=321, height=181)


def test_same_scene_object_twice_with_different_options(vk, renderer_for, out_dir):
    # A render's set= must not stick to the scene: the second render is the default pose.
    scene = vk.load(str(SCENES / "robot_arm.json"))
    r = renderer_for(W, H)
    r.render(scene, set={"theta": -120, "phi": 80}, shading="phong", camera={"eye": (1, 8, 3)})
    again = r.render(scene)
    expected = cli_capture(SCENES / "robot_arm.json", out_dir, W, H)
    assert_same_image(again["color"], expected["color"], "default render after a set= render")
