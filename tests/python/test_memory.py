"""1000 renders in a loop keep resident memory flat.

VmRSS (/proc/self/status) after 100 warm-up renders, then after 1000 more, at 64x64. The
bound, 8 MiB over 1000 renders: the colour array of one 64x64 render is 16 KiB, so keeping
(leaking) a single array, or any 8.4 KB, per render would add at least 8.2 MiB and fail;
what is not a leak (malloc's arenas, the driver's pipeline and descriptor caches, NumPy's
small-block pools) settles during the warm-up. The growth per 1000 renders is printed
(pytest -s shows it) and is in the assert message.
"""

import gc

import numpy as np

from conftest import SCENES

W, H = 64, 64
WARM_UP, LOOP = 100, 1000
BOUND_MIB = 8.0


def vm_rss_kib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                value, unit = line.split()[1:3]
                assert unit == "kB"
                return int(value)
    raise AssertionError("no VmRSS in /proc/self/status")


def measure(step):
    for i in range(WARM_UP):
        step(i)
    gc.collect()
    before = vm_rss_kib()
    for i in range(LOOP):
        step(WARM_UP + i)
    gc.collect()
    after = vm_rss_kib()
    return (after - before) / 1024.0, before / 1024.0, after / 1024.0


def report(what, growth, before, after):
    message = "%s: VmRSS %.1f MiB -> %.1f MiB, growth %.2f MiB per %d (bound %.0f MiB)" % (
        what, before, after, growth, LOOP, BOUND_MIB)
    print("\n" + message)
    return message


def test_render_loop_memory_flat(vk):
    scene = vk.load(str(SCENES / "robot_arm.json"))
    r = vk.Renderer(W, H)
    checksum = []

    def step(i):
        arrays = r.render(scene, set={"theta": float(i % 360 - 180)})
        checksum.append(int(arrays["color"][H // 2, W // 2, 0]))  # use the result, keep no array

    growth, before, after = measure(step)
    message = report("render() color", growth, before, after)
    assert growth < BOUND_MIB, message
    assert len(set(checksum)) > 1  # the renders did change with theta


def test_render_all_outputs_loop_memory_flat(vk):
    # with the depth and ID pass, and the legend and metadata dicts, every time
    scene = vk.load(str(SCENES / "human_figure.json"))
    r = vk.Renderer(W, H)

    def step(i):
        arrays = r.render(scene, set={"neck": float(i % 100 - 50)}, outputs=("color", "depth", "ids"))
        assert arrays["ids"].dtype == np.uint16
        r.last_legend, r.last_metadata

    growth, before, after = measure(step)
    message = report("render() color+depth+ids", growth, before, after)
    assert growth < BOUND_MIB, message


def test_frames_loop_memory_flat(vk):
    # the pipelined iterator: 1100 frames of one sweep, each dropped as soon as it is seen
    scene = vk.load(str(SCENES / "robot_arm.json"))
    r = vk.Renderer(W, H)
    frames = r.frames(scene, sweep={"theta": (-180.0, 180.0, WARM_UP + LOOP)})
    seen = []

    def step(i):
        index, values, arrays = next(frames)
        assert index == i
        seen.append(index)

    growth, before, after = measure(step)
    message = report("frames()", growth, before, after)
    assert growth < BOUND_MIB, message
    assert seen == list(range(WARM_UP + LOOP))
