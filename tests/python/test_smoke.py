"""The module's first promise: `render` gives the bytes `vkphong capture` writes."""
import os
import subprocess

import numpy as np

import vkphong

SOURCE = os.environ["VKPHONG_SOURCE_DIR"]
BINARY = os.environ["VKPHONG_BINARY"]
ROBOT_ARM = os.path.join(SOURCE, "assets", "scenes", "robot_arm.json")


def decoded_png(path, width, height):
    """The PNG's RGBA bytes as ffmpeg (not our reader) decodes them."""
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", str(path), "-f", "rawvideo", "-pix_fmt", "rgba", "-"],
                         check=True, capture_output=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(height, width, 4)


def test_robot_arm_render_equals_capture(tmp_path):
    png = tmp_path / "arm.png"
    subprocess.run([BINARY, "capture", ROBOT_ARM, "--width", "96", "--height", "64", "--set", "theta=75",
                    "-o", str(png)], check=True)
    renderer = vkphong.Renderer(96, 64)
    color = renderer.render(vkphong.load(ROBOT_ARM), set={"theta": 75})["color"]
    assert color.shape == (64, 96, 4) and color.dtype == np.uint8
    assert np.array_equal(color, decoded_png(png, 96, 64))
