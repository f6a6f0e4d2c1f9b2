#!/usr/bin/env python3
"""The viewer's frame against vkcube's, in one command (issue 23, part 4).

Under an Xvfb of its own (1280 x 1024 x 24), at 1280 x 720, round by round in a turning
order (each tool goes first in turn):

  vkphong view SCENE --width 1280 --height 720 --no-ui --no-vsync --bench --frames N
            for N = the scene's few and many frames; and the same with --baseline OTHER
  vkcube --c N --present_mode 0 --width 1280 --height 720      for N = 50 and 450

Per tool and scene, medians over the rounds of:
  median    the viewer's own --bench median frame of the long run (vkcube has none)
  wall      (wall(many) - wall(few)) / (many - few): spawn to exit, so start-up cancels;
            the one measure both programs get the same way (the issue's vkcube figure)
  cpu       the same difference of the process's CPU time (user + system, all threads,
            from wait4): what a frame costs the machine, steadier than wall on a busy one
  xvfb      the same difference of the X server's CPU time (lavapipe's X11 presentation:
            one XPutImage of the whole image per frame)
and the ratios vkphong / vkcube (wall) and vkphong / baseline (median, wall, cpu).

Scenes: assets/scenes/robot_arm.json, and the 1M-triangle torus of bench/model_bench.py
converted to GLB with assimp (skipped with a note if assimp is missing, or --no-torus).
Last, each build's screenshot of each scene (`view --frames 3 --no-ui --screenshot`)
is compared with the first build's (`vkphong compare`, tolerance 0).

    bench/viewer_bench.py [--runs N] [--binary build/vkphong] [--baseline OTHER_VKPHONG]
                          [--threads 2] [--no-torus]

LP_NUM_THREADS is pinned for every process (--threads, default 2) and printed, with the
load average at the start and the end. Needs Xvfb and vulkan-tools (scripts/install-deps.sh).
"""
import argparse
import os
import pathlib
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

from model_bench import start_xvfb, write_torus  # an Xvfb on a free display :91-:99; the torus
from scale_bench import VKCUBE_FRAMES, turned, viewer_frame_ms

ROOT = pathlib.Path(__file__).resolve().parent.parent
WIDTH, HEIGHT = 1280, 720
# (few, many) frames per viewer run: the torus takes ~100 ms a frame.
FRAMES = {"robot_arm": (50, 450), "torus_1m": (10, 40)}


def fail(message):
    sys.exit(f"viewer_bench: {message}")


def cpu_seconds(pid):
    """User + system CPU time of a running process (its /proc stat), in seconds."""
    fields = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def timed(cmd, env, xvfb_pid):
    """(wall s, CPU s of the process and its threads, X server CPU s, output) of one run."""
    x0, start = cpu_seconds(xvfb_pid), time.perf_counter()
    proc = subprocess.Popen([str(c) for c in cmd], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall, xcpu = time.perf_counter() - start, cpu_seconds(xvfb_pid) - x0
    text = out.decode(errors="replace")
    if os.waitstatus_to_exitcode(status) != 0:
        fail(f"{' '.join(map(str, cmd))} failed ({os.waitstatus_to_exitcode(status)}):\n{text}")
    return wall, usage.ru_utime + usage.ru_stime, xcpu, text


def view_command(binary, scene, frames):
    return [binary, "view", scene, "--width", WIDTH, "--height", HEIGHT, "--no-ui", "--no-vsync", "--bench",
            "--frames", frames]


def cube_command(frames):
    return ["vkcube", "--c", frames, "--present_mode", 0, "--width", WIDTH, "--height", HEIGHT]


class Bench:
    """Every tool's per-frame figures per scene, one entry per round."""

    def __init__(self, builds, scenes, env, xvfb_pid):
        self.builds, self.scenes, self.env, self.xvfb_pid = builds, scenes, env, xvfb_pid
        self.figures = {}  # (scene, tool) -> [{"median", "wall", "cpu", "xvfb"}]

    def measure(self, scene, tool):
        few, many = FRAMES[scene] if tool != "vkcube" else VKCUBE_FRAMES
        command = (lambda n: cube_command(n)) if tool == "vkcube" else (
            lambda n: view_command(self.builds[tool], self.scenes[scene], n))
        a, b = (timed(command(n), self.env, self.xvfb_pid) for n in (few, many))
        per = [(b[i] - a[i]) * 1000 / (many - few) for i in range(3)]
        figures = {"wall": per[0], "cpu": per[1], "xvfb": per[2]}
        if tool != "vkcube":
            figures["median"] = viewer_frame_ms(b[3])
        self.figures.setdefault((scene, tool), []).append(figures)

    def round(self, k):
        for scene in self.scenes:
            for tool in turned([*self.builds, "vkcube"], k):
                if tool == "vkcube" and scene != next(iter(self.scenes)):
                    continue  # one cube per round: it draws the same whatever the scene
                self.measure(scene, tool)

    def median(self, scene, tool, what):
        return statistics.median(f[what] for f in self.figures[scene, tool])


def print_results(bench, runs):
    cube = next(iter(bench.scenes))
    print(f"\nper frame, ms, medians of {runs} rounds; vkcube: (t{VKCUBE_FRAMES[1]} - t{VKCUBE_FRAMES[0]}) / "
          f"{VKCUBE_FRAMES[1] - VKCUBE_FRAMES[0]}, its cpu and xvfb likewise")
    print(f"{'scene':10} {'tool':9} {'median':>7} {'wall':>7} {'cpu':>7} {'xvfb':>6} {'wall/cube':>9} "
          f"{'median/base':>11} {'wall/base':>9} {'cpu/base':>8}")
    c = {w: bench.median(cube, "vkcube", w) for w in ("wall", "cpu", "xvfb")}
    print(f"{'(any)':10} {'vkcube':9} {'':>7} {c['wall']:7.2f} {c['cpu']:7.2f} {c['xvfb']:6.2f}")
    for scene in bench.scenes:
        for tool in bench.builds:
            m = {w: bench.median(scene, tool, w) for w in ("median", "wall", "cpu", "xvfb")}
            line = (f"{scene:10} {tool:9} {m['median']:7.2f} {m['wall']:7.2f} {m['cpu']:7.2f} {m['xvfb']:6.2f} "
                    f"{m['wall'] / c['wall']:8.2f}x")
            if tool != "baseline" and "baseline" in bench.builds:
                line += "".join(f" {m[w] / bench.median(scene, 'baseline', w):{n}.2f}x"
                                for w, n in (("median", 10), ("wall", 8), ("cpu", 7)))
            print(line)


def compare_screenshots(builds, scenes, env, work):
    """Each build's screenshot of each scene against the first build's, exactly."""
    first = next(iter(builds))
    for scene, path in scenes.items():
        shots = {}
        for tool, binary in builds.items():
            shots[tool] = work / f"{scene}-{tool}.png"
            cmd = [binary, "view", path, "--width", WIDTH, "--height", HEIGHT, "--frames", 3, "--no-ui",
                   "--screenshot", shots[tool]]
            subprocess.run([str(c) for c in cmd], env=env, check=True, capture_output=True)
        for tool in builds:
            if tool == first:
                continue
            proc = subprocess.run([builds[first], "compare", shots[first], shots[tool]], capture_output=True, text=True)
            said = "identical" if proc.returncode == 0 else f"DIFFERENT: {(proc.stdout + proc.stderr).strip()}"
            print(f"screenshot {scene}: {tool} against {first}: {said}")


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="rounds (default 5)")
    ap.add_argument("--binary", default=str(ROOT / "build" / "vkphong"))
    ap.add_argument("--baseline", help="another vkphong binary timed in the same alternation (A/B)")
    ap.add_argument("--threads", default="2", help="LP_NUM_THREADS for every process")
    ap.add_argument("--no-torus", action="store_true", help="the robot arm only")
    args = ap.parse_args()
    if args.runs < 1:
        fail("--runs must be at least 1")
    for what, path in (("--binary", args.binary), ("--baseline", args.baseline)):
        if path and not os.access(path, os.X_OK):
            fail(f"{what} {path}: no such executable")
    for tool in ("Xvfb", "vkcube"):
        if not shutil.which(tool):
            fail(f"{tool} not found (scripts/install-deps.sh)")
    return args


def scenes_in(work, no_torus):
    scenes = {"robot_arm": str(ROOT / "assets" / "scenes" / "robot_arm.json")}
    if no_torus:
        return scenes
    if not shutil.which("assimp"):
        print("viewer_bench: assimp not found: the torus is left out (scripts/install-deps.sh --model-bench)")
        return scenes
    obj, glb = work / "torus_1m.obj", work / "torus_1m.glb"
    write_torus(obj, 1000, 500)
    subprocess.run(["assimp", "export", str(obj), str(glb)], check=True, stdout=subprocess.DEVNULL)
    scenes["torus_1m"] = str(glb)
    return scenes


def bench_all(args, builds, work, display, xvfb_pid):
    scenes = scenes_in(work, args.no_torus)
    env = dict(os.environ, LP_NUM_THREADS=args.threads, DISPLAY=display)
    print(f"viewer_bench: {WIDTH} x {HEIGHT}, LP_NUM_THREADS={args.threads}, {args.runs} rounds after one "
          f"warm-up, tools alternating in a turning order; Xvfb {display}; load average "
          f"{os.getloadavg()[0]:.2f} at the start", flush=True)
    bench = Bench(builds, scenes, env, xvfb_pid)
    bench.round(0)  # warm-up: the file cache, the drivers' first loads
    bench.figures.clear()
    for k in range(args.runs):
        bench.round(k)
    print_results(bench, args.runs)
    compare_screenshots(builds, scenes, env, work)
    print(f"\nload average {os.getloadavg()[0]:.2f} at the end")


def main():
    args = parse_args()
    builds = {"vkphong": args.binary, **({"baseline": args.baseline} if args.baseline else {})}
    xvfb, display = start_xvfb()
    try:
        with tempfile.TemporaryDirectory(prefix="vkphong-viewer-bench-") as work:
            bench_all(args, builds, pathlib.Path(work), display, xvfb.pid)
    finally:
        xvfb.terminate()  # not kill(): Xvfb then leaves its lock file, and the display looks taken
        xvfb.wait()


if __name__ == "__main__":
    main()
