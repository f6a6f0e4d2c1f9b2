"""render(outputs=("ids",)): the covering draw's index + 1, 0 for background.

Three boxes written here: C in front (nearer the eye, drawn first), A left and B right
behind it, C overlapping both on screen. Each box is also captured alone by the CLI (same
camera, same size, one sample): where that image differs from the background colour, the
box covers the pixel. So with draw order C, A, B (ids 1, 2, 3): ids == 1 exactly where C
alone covers; ids == 2 where A alone covers and C does not (C is in front); ids == 3 likewise
for B; 0 elsewhere, every pixel checked. The legend must name the draws as scene.inspect()
does, and the array and legend must equal the CLI's --output-ids PNG and its JSON.
"""

import numpy as np
import pytest

from conftest import (DATA_DIR, SCENES, assert_same_image, box_scene, cli_capture, json_equal,
                      write_scene)

W, H = 128, 80
CAMERA = {"eye": [0, 0, 10], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 30, "near": 1, "far": 20}
BOXES = [  # draw order: C first, so the depth test, not the order, decides the overlap
    {"name": "C", "center": (0.0, -0.2, 2.0), "size": (3.0, 0.8, 1.0)},
    {"name": "A", "center": (-1.8, 0.0, 0.0), "size": (1.4, 1.8, 1.4)},
    {"name": "B", "center": (1.8, 0.3, -0.5), "size": (1.2, 1.2, 1.2)},
]
IN_FRONT = {"C": [], "A": ["C"], "B": ["C"]}  # who may hide each box (A and B never overlap)


def coverage_alone(tmp_path, box):
    path = write_scene(tmp_path, "alone_%s.json" % box["name"], box_scene([box], camera=CAMERA))
    colour = cli_capture(path, tmp_path, W, H, name="alone_%s.png" % box["name"])["color"]
    background = colour[0, 0]
    assert background[:3].tolist() == [0, 0, 0], "corner pixel %s is not the black background" % background
    covered = np.any(colour != background, axis=-1)
    assert covered.sum() > 50, "box %s covers too little to test" % box["name"]
    return covered


def test_ids_equal_each_draws_coverage(vk, renderer_for, tmp_path):
    path = write_scene(tmp_path, "three.json", box_scene(BOXES, camera=CAMERA))
    scene = vk.load(str(path))
    r = renderer_for(W, H)
    result = r.render(scene, outputs=("ids",))
    ids = result["ids"]
    assert ids.dtype == np.uint16 and ids.shape == (H, W)
    alone = {box["name"]: coverage_alone(tmp_path, box) for box in BOXES}
    # the case tests the overlap: C hides part of A and part of B
    assert np.any(alone["C"] & alone["A"]) and np.any(alone["C"] & alone["B"])
    assert not np.any(alone["A"] & alone["B"])
    expected = np.zeros((H, W), dtype=np.uint16)
    for k, box in enumerate(BOXES):
        visible = alone[box["name"]].copy()
        for other in IN_FRONT[box["name"]]:
            visible &= ~alone[other]
        expected[visible] = k + 1
    assert_same_image(ids, expected, "ids against each box's coverage alone")

    # the legend names the draws as inspect() does
    legend = r.last_legend
    draws = scene.inspect()["draws"]
    assert legend["background"] == 0
    assert [e["index"] for e in legend["ids"]] == [1, 2, 3]
    assert [e["draw"] for e in legend["ids"]] == [0, 1, 2]
    assert [e["node"] for e in legend["ids"]] == ["world/C", "world/A", "world/B"]
    for entry, draw in zip(legend["ids"], draws):
        for key in ("node", "geometry", "mesh", "material"):
            assert entry[key] == draw[key], (key, entry, draw)

    # and the CLI's ID image and legend
    cli = cli_capture(path, tmp_path, W, H, ids=True)
    assert_same_image(ids, cli["ids"], "ids against the CLI's --output-ids PNG")
    json_equal(legend, cli["legend"])


@pytest.mark.parametrize("name", ["robot_arm.json", "human_figure.json", "connecting_primitives.json"])
def test_lecture_scene_ids_equal_cli(vk, renderer_for, tmp_path, name):
    scene = vk.load(str(SCENES / name))
    r = renderer_for(W, H)
    result = r.render(scene, outputs=("ids",), set=None)
    cli = cli_capture(SCENES / name, tmp_path, W, H, ids=True)
    assert_same_image(result["ids"], cli["ids"], "ids of %s" % name)
    json_equal(r.last_legend, cli["legend"])
    draws = scene.inspect()["draws"]
    assert len(r.last_legend["ids"]) == len(draws)
    assert [e["node"] for e in r.last_legend["ids"]] == [d["node"] for d in draws]
    # every id in the image is a listed draw or background
    assert set(np.unique(result["ids"]).tolist()) <= set(range(len(draws) + 1))


def test_ids_with_set_and_samples_4(vk, renderer_for, tmp_path):
    # the ID pass is one sample at the pixel centre whatever the colour's samples
    scene = vk.load(str(SCENES / "robot_arm.json"))
    r = renderer_for(W, H, 4)
    result = r.render(scene, set={"theta": -45, "psi": 20}, outputs=("ids", "color"))
    cli = cli_capture(SCENES / "robot_arm.json", tmp_path, W, H, ids=True, samples=4,
                      set={"theta": -45, "psi": 20})
    assert_same_image(result["ids"], cli["ids"], "ids at samples 4")
    assert_same_image(result["color"], cli["color"], "colour at samples 4 beside ids")


def test_model_file_ids_equal_cli(vk, renderer_for, tmp_path):
    path = DATA_DIR / "gltf" / "hierarchy.gltf"
    scene = vk.load(str(path))
    r = renderer_for(W, H)
    result = r.render(scene, outputs=("ids",))
    cli = cli_capture(path, tmp_path, W, H, ids=True)
    assert_same_image(result["ids"], cli["ids"], "ids of hierarchy.gltf")
    json_equal(r.last_legend, cli["legend"])
