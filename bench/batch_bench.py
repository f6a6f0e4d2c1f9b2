#!/usr/bin/env python3
"""A batch in one process against one process per frame (issue 11's benchmark).

The same 240 frames of the robot arm at 512x512 (theta swept from -180 to 180), made
two ways in one command, alternating A/B for --runs rounds:

    A  vkphong capture robot_arm.json --sweep theta=-180:180:240 -o DIR/%04d.png   (one process)
    B  vkphong capture robot_arm.json --set theta=V -o DIR/V.png                    (240 processes, one after another)

It prints the median wall time of each, frames/s, and the ratio of time per frame (B / A);
then peak memory (ru_maxrss from wait4) of the one-process batch at 240 and at 2400 frames,
which should be flat. A few frames of A are checked against B's files with
`vkphong compare` (pixels equal). LP_NUM_THREADS is pinned (default 2) and printed.

    bench/batch_bench.py [--runs N] [--binary build/vkphong] [--threads T]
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

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENE = ROOT / "assets" / "scenes" / "robot_arm.json"
SIZE = ["--width", "512", "--height", "512"]


def run(cmd, env):
    """(wall seconds, peak RSS MiB) of one process. wait4's ru_maxrss is the child's own
    peak: this Python process is far smaller than vkphong, so the RSS it starts the child
    with (Linux keeps the larger over exec) does not show."""
    start = time.perf_counter()
    proc = subprocess.Popen([str(c) for c in cmd], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    err = proc.stderr.read().decode(errors="replace")
    proc.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"batch_bench: {' '.join(map(str, cmd))} failed:\n{err}")
    return wall, usage.ru_maxrss / 1024.0


def sweep_values(count):
    """What --sweep theta=-180:180:COUNT renders, as --set takes it back exactly."""
    return [-180.0 + k * 360.0 / (count - 1) if k < count - 1 else 180.0 for k in range(count)]


def one_process(binary, out, frames, env):
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir()
    return run([binary, "capture", SCENE, "--sweep", f"theta=-180:180:{frames}", *SIZE,
                "-o", out / "%04d.png", "--progress", "none"], env)


def many_processes(binary, out, frames, env):
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir()
    start = time.perf_counter()
    for k, theta in enumerate(sweep_values(frames)):
        run([binary, "capture", SCENE, "--set", f"theta={theta:.9g}", *SIZE, "-o", out / f"{k:04d}.png"], env)
    return time.perf_counter() - start


def same_pixels(binary, a, b):
    return subprocess.run([binary, "compare", a, b], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--binary", default=str(ROOT / "build" / "vkphong"))
    ap.add_argument("--threads", default="2", help="LP_NUM_THREADS")
    args = ap.parse_args()
    env = dict(os.environ, LP_NUM_THREADS=args.threads)
    for name in [n for n in env if n.startswith("SLURM_") or n == "JOB_COMPLETION_INDEX"]:
        del env[name]  # the batch must render all its frames
    frames = 240
    work = pathlib.Path(tempfile.mkdtemp(prefix="vkphong-batch-bench-"))
    try:
        batch, single = [], []
        for _ in range(args.runs):
            batch.append(one_process(args.binary, work / "batch", frames, env)[0])
            single.append(many_processes(args.binary, work / "single", frames, env))
        for k in (0, 97, frames - 1):
            name = f"{k:04d}.png"
            if not same_pixels(args.binary, work / "batch" / name, work / "single" / name):
                sys.exit(f"batch_bench: frame {k} of the batch differs from its single capture")
        a, b = statistics.median(batch), statistics.median(single)
        print(f"LP_NUM_THREADS={args.threads}, {frames} frames of robot_arm.json at 512x512, "
              f"medians of {args.runs} alternating runs; load {os.getloadavg()[0]:.2f}")
        print(f"{'':28} {'wall':>9} {'frames/s':>9} {'ms/frame':>9}")
        print(f"{'A one process (batch)':28} {a:8.2f}s {frames / a:9.1f} {1000 * a / frames:9.2f}")
        print(f"{'B one process per frame':28} {b:8.2f}s {frames / b:9.1f} {1000 * b / frames:9.2f}")
        print(f"B / A time per frame: {b / a:.1f}x (target >= 8x); batch {frames / a:.1f} frames/s (target >= 30)")

        memory = {}
        for count in (240, 2400):
            walls, peaks = zip(*[one_process(args.binary, work / "batch", count, env) for _ in range(args.runs)])
            memory[count] = (statistics.median(walls), statistics.median(peaks))
        for count, (wall, peak) in memory.items():
            print(f"batch of {count:5} frames: peak RSS {peak:6.1f} MiB, {count / wall:.1f} frames/s")
        print(f"peak RSS 2400 / 240 frames: {memory[2400][1] / memory[240][1]:.2f}x (flat: about 1)")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
