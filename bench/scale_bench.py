#!/usr/bin/env python3
"""vkphong at scale against OSMesa's fixed-function GL, the viewer and vkcube, in one command
(issue 23's benchmark).

The scenes of bench/scale_scenes.py (flat grids of 1k, 10k and 100k boxes, a 1,000-deep
chain, random trees of 1k and 10k nodes), generated into a temporary folder, then:

  capture   per scene, --runs rounds, the tools alternating in an order that turns each round:
              vkphong capture SCENE -o OUT.png --width 1024 --height 1024 --timings
              scale_gl SCENE OUT.png 1024 1024      (bench/scale_gl.cpp: tests/glref's OSMesa
                                                     fixed-function drawing, the same PNG encoder)
            wall time from spawn to exit, medians, the ratio vkphong / OSMesa, and both
            programs' phase medians. One warm-up of each first (the file cache).
  viewer    vkphong view SCENE --width 1024 --height 1024 --frames F --no-ui --no-vsync --bench
            (its median frame, the first frame left out) under an Xvfb of its own, and
            vkcube --c 450 / --c 50 --present_mode 0 at the same size, timed as the difference
            over 400 frames so its start-up cancels; alternating round by round.
  --baseline OTHER_VKPHONG  runs a second vkphong build in the same alternation, for an A/B of
            a change: its capture and frame medians and new / baseline.
  images    the first vkphong and OSMesa images of each scene compared (`vkphong compare
            --tolerance 2`: how many pixels differ by more); --keep DIR keeps them.

LP_NUM_THREADS is pinned for every process (--threads, default 2) and printed.

    bench/scale_bench.py [--runs N] [--quick] [--binary build/vkphong] [--baseline OTHER_VKPHONG]
                         [--gl build/bench/scale_gl] [--threads 2] [--keep DIR]

--quick: 3 rounds, no 100k grid, fewer viewer frames. scale_gl is built with the bench
preset (`cmake --preset bench && cmake --build build --target scale_gl`); the viewer and
vkcube need Xvfb and vulkan-tools (scripts/install-deps.sh).
"""
import argparse
import os
import pathlib
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import scale_scenes
from model_bench import start_xvfb  # an Xvfb of its own on a free display :91-:99

ROOT = pathlib.Path(__file__).resolve().parent.parent
SIZE = 1024
# capture --timings, in order (docs/cli.md); "scene" and "render" are a baseline's from before the split.
PHASES = ["load", "traversal", "setup", "scene", "instance", "device", "pipeline", "record", "gpu", "render", "cache",
          "readback", "png", "teardown", "write"]
GL_PHASES = ["load", "draw", "png", "write"]
VKCUBE_FRAMES = (50, 450)


def fail(message):
    sys.exit(f"scale_bench: {message}")


def run(cmd, env):
    """(wall seconds, stdout + stderr text) of one process; a failure ends the bench."""
    start = time.perf_counter()
    proc = subprocess.run([str(c) for c in cmd], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    wall = time.perf_counter() - start
    text = proc.stdout.decode(errors="replace")
    if proc.returncode != 0:
        fail(f"{' '.join(map(str, cmd))} failed ({proc.returncode}):\n{text}")
    return wall, text


def phases_of(text, tag):
    """{phase: seconds} from lines "TAG PHASE SECONDS"; repeated phases add up."""
    phases = {}
    for line in text.splitlines():
        words = line.split()
        if len(words) == 3 and words[0] == tag:
            phases[words[1]] = phases.get(words[1], 0.0) + float(words[2])
    return phases


def viewer_frame_ms(text):
    """The median of `view --bench`'s line "N frames, median M ms, p99 P ms (...)"."""
    for line in text.splitlines():
        if "frames, median" in line:
            return float(line.split("median")[1].split()[0])
    fail(f"no frame times in the viewer's output:\n{text}")


def turned(items, k):
    """`items` rotated by k: each tool goes first in turn, none always follows another."""
    k %= len(items)
    return items[k:] + items[:k]


def median_phases(texts, tag):
    by_phase = {}
    for text in texts:
        for phase, seconds in phases_of(text, tag).items():
            by_phase.setdefault(phase, []).append(seconds)
    return {phase: statistics.median(v) for phase, v in by_phase.items()}


class Capture:
    """The capture half: every tool's command per scene, its walls and outputs."""

    def __init__(self, args, builds, scenes, work, env):
        self.args, self.builds, self.scenes, self.work, self.env = args, builds, scenes, work, env
        self.walls = {(s, t): [] for s in scenes for t in [*builds, "osmesa"]}
        self.texts = {(s, t): [] for s in scenes for t in [*builds, "osmesa"]}

    def out(self, scene, tool):
        return self.work / f"{scene}-{tool}.png"

    def command(self, scene, tool):
        path = self.scenes[scene]
        if tool == "osmesa":
            return [self.args.gl, path, self.out(scene, tool), SIZE, SIZE]
        return [self.builds[tool], "capture", path, "-o", self.out(scene, tool), "--width", SIZE, "--height", SIZE,
                "--timings"]

    def round(self, k, record=True):
        for scene in self.scenes:
            for tool in turned([*self.builds, "osmesa"], k):
                wall, text = run(self.command(scene, tool), self.env)
                if record:
                    self.walls[scene, tool].append(wall)
                    self.texts[scene, tool].append(text)

    def keep_first_images(self):
        """The images of the first timed round, to compare and to keep."""
        for scene in self.scenes:
            for tool in [*self.builds, "osmesa"]:
                shutil.copy(self.out(scene, tool), self.work / f"first-{scene}-{tool}.png")

    def median(self, scene, tool):
        return statistics.median(self.walls[scene, tool])

    def phases(self, scene, tool):
        return median_phases(self.texts[scene, tool], "scale-gl-timing" if tool == "osmesa" else "vkphong-timing")


class Viewer:
    """The viewer half: each build's median frame per scene, and vkcube's frame."""

    def __init__(self, args, builds, scenes, env, frames):
        self.args, self.builds, self.scenes, self.env, self.frames = args, builds, scenes, env, frames
        self.frame = {(s, t): [] for s in scenes for t in builds}
        self.vkcube = []

    def view(self, scene, tool):
        _, text = run([self.builds[tool], "view", self.scenes[scene], "--width", SIZE, "--height", SIZE,
                       "--frames", self.frames(scene), "--no-ui", "--no-vsync", "--bench"], self.env)
        return viewer_frame_ms(text)

    def cube_ms(self):
        few, many = (run(["vkcube", "--c", n, "--present_mode", 0, "--width", SIZE, "--height", SIZE], self.env)[0]
                     for n in VKCUBE_FRAMES)
        return 1000 * (many - few) / (VKCUBE_FRAMES[1] - VKCUBE_FRAMES[0])

    def round(self, k):
        for scene in self.scenes:
            for tool in turned(list(self.builds), k):
                self.frame[scene, tool].append(self.view(scene, tool))
        self.vkcube.append(self.cube_ms())

    def median(self, scene, tool):
        return statistics.median(self.frame[scene, tool])


def draws_of(path):
    """Boxes drawn: one geometry item each, counted in the file without the loader."""
    return path.read_text().count('"mesh":')


def image_check(binary, capture, scene, tool):
    """How many pixels differ by more than 2 between a vkphong and the OSMesa image."""
    proc = subprocess.run([binary, "compare", "--tolerance", "2", capture.work / f"first-{scene}-{tool}.png",
                           capture.work / f"first-{scene}-osmesa.png"], capture_output=True, text=True)
    said = proc.stdout + proc.stderr  # agreement is reported on stdout, a difference on stderr
    found = re.search(r"(\d+) of \d+ pixels", said)
    if proc.returncode not in (0, 3) or not found:
        fail(f"vkphong compare failed ({proc.returncode}): {said}")
    return found.group(1)


def print_capture(capture, draws, binary):
    builds = list(capture.builds)
    print(f"\ncapture, {SIZE} x {SIZE}: wall time spawn to exit, medians of {capture.args.runs} (ms)")
    head = f"{'scene':12} {'draws':>7} {'vkphong':>9} {'OSMesa':>9} {'ratio':>6} {'differ':>8}"
    if "baseline" in builds:
        head += f" {'baseline':>9} {'ratio':>6} {'new/base':>8}"
    print(head)
    for scene in capture.scenes:
        v, g = capture.median(scene, "vkphong"), capture.median(scene, "osmesa")
        line = (f"{scene:12} {draws[scene]:7} {v * 1e3:9.0f} {g * 1e3:9.0f} {v / g:5.2f}x "
                f"{image_check(binary, capture, scene, 'vkphong'):>8}")
        if "baseline" in builds:
            b = capture.median(scene, "baseline")
            line += f" {b * 1e3:9.0f} {b / g:5.2f}x {v / b:7.2f}x"
        print(line)
    print(f"  differ: pixels (of {SIZE * SIZE}) more than 2/255 apart, vkphong's first image against OSMesa's")


def print_phases(capture):
    print("\nphases, medians (ms). vkphong --timings (docs/cli.md): load = read and check the scene, traversal = "
          "prepareFrame,\n  setup = shaders and the last checks, pipeline = renderer and mesh upload, record = "
          "command recording with\n  the pipelines' first builds, gpu = submit to fence, png = encode (a baseline from "
          "before the split: scene = load\n  + traversal + setup, render = record + gpu). "
          "OSMesa: load, draw = context + traversal + draws + glFinish, png = encode")
    for scene in capture.scenes:
        for tool in capture.builds:
            ph = capture.phases(scene, tool)
            label = scene if tool == "vkphong" else "  baseline"
            print(f"  {label:12} " + "  ".join(f"{p} {ph[p] * 1e3:.1f}" for p in PHASES if p in ph))
        ph = capture.phases(scene, "osmesa")
        print(f"  {'  OSMesa':12} " + "  ".join(f"{p} {ph[p] * 1e3:.1f}" for p in GL_PHASES if p in ph))


def print_viewer(viewer):
    cube = statistics.median(viewer.vkcube)
    print(f"\nviewer, {SIZE} x {SIZE} under Xvfb, --no-ui --no-vsync: median frame (ms), medians of "
          f"{viewer.args.runs}; vkcube {cube:.2f} ms a frame ((t{VKCUBE_FRAMES[1]} - t{VKCUBE_FRAMES[0]}) / "
          f"{VKCUBE_FRAMES[1] - VKCUBE_FRAMES[0]})")
    head = f"{'scene':12} {'frames':>6} {'vkphong':>9} {'/vkcube':>8}"
    if "baseline" in viewer.builds:
        head += f" {'baseline':>9} {'new/base':>8}"
    print(head)
    for scene in viewer.scenes:
        v = viewer.median(scene, "vkphong")
        line = f"{scene:12} {viewer.frames(scene):6} {v:9.2f} {v / cube:7.2f}x"
        if "baseline" in viewer.builds:
            b = viewer.median(scene, "baseline")
            line += f" {b:9.2f} {v / b:7.2f}x"
        print(line)


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, help="rounds of every measurement (default 5, --quick 3)")
    ap.add_argument("--quick", action="store_true", help="3 rounds, no 100k grid, fewer viewer frames")
    ap.add_argument("--binary", default=str(ROOT / "build" / "vkphong"))
    ap.add_argument("--baseline", help="another vkphong binary timed in the same alternation (A/B)")
    ap.add_argument("--gl", default=str(ROOT / "build" / "bench" / "scale_gl"), help="bench/scale_gl.cpp's binary")
    ap.add_argument("--threads", default="2", help="LP_NUM_THREADS for every process")
    ap.add_argument("--keep", help="keep the first image of each tool and scene in this folder")
    args = ap.parse_args()
    if args.runs is None:
        args.runs = 3 if args.quick else 5
    if args.runs < 1:
        fail("--runs must be at least 1")
    for what, path in (("--binary", args.binary), ("--baseline", args.baseline), ("--gl", args.gl)):
        if path and not os.access(path, os.X_OK):
            hint = " (cmake --preset bench && cmake --build build --target scale_gl)" if what == "--gl" else ""
            fail(f"{what} {path}: no such executable{hint}")
    for tool in ("Xvfb", "vkcube"):
        if not shutil.which(tool):
            fail(f"{tool} not found (scripts/install-deps.sh)")
    return args


def viewer_frames(quick):
    """Frames per viewer run: enough for a median, few where a frame takes long."""
    return lambda scene: 6 if scene == "grid_100k" else (10 if quick else 20)


def bench(args, work, display):
    builds = {"vkphong": args.binary, **({"baseline": args.baseline} if args.baseline else {})}
    names = [n for n in scale_scenes.SCENES if not (args.quick and n == "grid_100k")]
    scenes = {name: scale_scenes.write(work, name) for name in names}
    env = dict(os.environ, LP_NUM_THREADS=args.threads)
    print(f"scale_bench: LP_NUM_THREADS={args.threads}, {args.runs} rounds after one warm-up, tools alternating "
          f"in a turning order; Xvfb {display}; load average {os.getloadavg()[0]:.2f} at the start", flush=True)
    capture = Capture(args, builds, scenes, work, env)
    capture.round(0, record=False)  # warm-up: the file cache, the drivers' first loads
    for k in range(args.runs):
        capture.round(k)
        if k == 0:
            capture.keep_first_images()
    viewer = Viewer(args, builds, scenes, dict(env, DISPLAY=display), viewer_frames(args.quick))
    for k in range(args.runs):
        viewer.round(k)
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        for image in work.glob("first-*.png"):
            shutil.copy(image, pathlib.Path(args.keep) / image.name[len("first-"):])
    print_capture(capture, {name: draws_of(path) for name, path in scenes.items()}, args.binary)
    print_phases(capture)
    print_viewer(viewer)
    print(f"\nload average {os.getloadavg()[0]:.2f} at the end")


def main():
    args = parse_args()
    work = pathlib.Path(tempfile.mkdtemp(prefix="vkphong-scale-bench-"))
    xvfb, display = start_xvfb()
    try:
        bench(args, work, display)
    finally:
        xvfb.terminate()
        xvfb.wait()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
