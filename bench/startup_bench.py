#!/usr/bin/env python3
"""One capture's start-up: `vkphong capture` of a scene against the OSMesa program doing the same.

Times whole processes, each variant once per round, alternating, N rounds after one
warm-up of each, and prints medians and ratios:

    vkphong capture SCENE -o out.png --width W --height H --timings
    startup_gl out.png W H       (tests/glref/inspect_harness.c with bench/startup_gl.c: the
                                  scene's fixed-function GL on OSMesa, the PNG written with
                                  vkphong's libpng settings)
    inspect_harness out.png W H  (the same with the harness's own PNG, libpng's defaults:
                                  "harness's PNG")

with the caches either cold or warm. Cold: a fresh, empty XDG_CACHE_HOME for the run,
so neither vkphong's pipeline cache ($XDG_CACHE_HOME/vkphong) nor Mesa's shader cache
($XDG_CACHE_HOME/mesa_shader_cache, used by lavapipe and by OSMesa's llvmpipe alike) has
anything. Warm: one XDG_CACHE_HOME per variant, filled by its warm-up run. "warm, no
vkphong cache" is warm with VKPHONG_PIPELINE_CACHE=0: Mesa's cache alone. --baseline adds
another vkphong binary (a build of the commit before a change) in the same alternation.

Wall time is spawn to exit; CPU time (user + system, every thread) and peak RSS from wait4
(this Python process is smaller than either program, so its peak does not leak into
theirs). On a busy machine the CPU time is the steadier figure, but it does not show what
threads gain: vkphong makes its Vulkan instance and device while it loads the scene.
VK_ICD_FILENAMES is passed on as set (printed): unset, the loader opens every installed
driver, which on Debian's Mesa adds about half to the instance phase. Each variant's
--timings phases are printed as medians, with its time to the device: the phases through
"device", what making the instance and device beside the scene's loading shortens. LP_NUM_THREADS is set for every
process (default 2: both programs rasterize on llvmpipe). The GL programs are compiled
first with cc against OSMesa (libosmesa6-dev) and libpng, from `vkphong inspect SCENE
--format gl`, tests/glref/inspect_harness.c and bench/startup_gl.c. Both images are compared once
(`vkphong compare`, a channel may differ by 2) and kept with --keep DIR.

    bench/startup_bench.py [--runs N] [--binary build/vkphong] [--baseline OTHER_VKPHONG]
                           [--threads T] [--scene SCENE] [--size W H] [--keep DIR]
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


def build_gl_programs(binary, scene, work: pathlib.Path, cc):
    """Two OSMesa programs for `scene`: tests/glref/inspect_harness.c drawing the scene's C
    from `inspect --format gl`, with bench/startup_gl.c's sphere and cylinder; startup_gl
    writes its PNG with vkphong's libpng settings, inspect_harness with libpng's defaults."""
    scene_c = work / "scene.c"
    with scene_c.open("w") as out:
        subprocess.run([binary, "inspect", str(scene), "--format", "gl"], stdout=out, check=True)
    osmesa = subprocess.run(["pkg-config", "--cflags", "--libs", "osmesa"], capture_output=True, text=True,
                            check=True).stdout.split()
    flags = ["-O2", "-std=c99", "-D_DEFAULT_SOURCE", "-Wall", "-Wextra", "-Werror"]
    harness, meshes = str(ROOT / "tests/glref/inspect_harness.c"), str(ROOT / "bench/startup_gl.c")
    fast_png = work / "harness_fast_png.o"
    subprocess.run([cc, *flags, "-c", "-Dpng_image_write_to_file=startup_gl_write_png", harness, "-o",
                    str(fast_png)], check=True)
    ours, theirs = work / "startup_gl", work / "inspect_harness"
    libs = [*osmesa, "-lpng", "-lm"]
    subprocess.run([cc, *flags, meshes, str(scene_c), str(fast_png), *libs, "-o", str(ours)], check=True)
    subprocess.run([cc, *flags, meshes, str(scene_c), harness, *libs, "-o", str(theirs)], check=True)
    return ours, theirs


def run_once(cmd, env):
    """(wall seconds, peak RSS MiB, stderr, CPU seconds) of one process."""
    with tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        proc = subprocess.Popen([str(c) for c in cmd], env=env, stdout=subprocess.DEVNULL, stderr=err)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - start
        proc.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        text = err.read().decode(errors="replace")
    if proc.returncode != 0:
        sys.exit(f"startup_bench: {' '.join(map(str, cmd))} exited {proc.returncode}:\n{text}")
    return wall, usage.ru_maxrss / 1024.0, text, usage.ru_utime + usage.ru_stime


def phases_of(stderr):
    phases = {}
    for line in stderr.splitlines():
        words = line.split()
        if len(words) == 3 and words[0] == "vkphong-timing":
            phases[words[1]] = phases.get(words[1], 0.0) + float(words[2])
    return phases


class Variant:
    def __init__(self, name, cmd, cold, env=None):
        self.name, self.cmd, self.cold, self.env = name, cmd, cold, env or {}
        self.walls, self.rss, self.phases, self.cpu = [], [], [], []
        self.warm_home = None

    def run(self, base_env, scratch: pathlib.Path, record=True):
        home = pathlib.Path(tempfile.mkdtemp(prefix="cold-", dir=scratch)) if self.cold else self.warm_home
        wall, rss, err, cpu = run_once(self.cmd, dict(base_env, XDG_CACHE_HOME=str(home), **self.env))
        if self.cold:
            shutil.rmtree(home)
        if record:
            self.walls.append(wall)
            self.rss.append(rss)
            self.cpu.append(cpu)
            self.phases.append(phases_of(err))


def variants_for(args, out_dir, gl_programs):
    size = [str(args.size[0]), str(args.size[1])]

    def capture(binary, tag):
        return [binary, "capture", args.scene, "-o", out_dir / f"{tag}.png", "--width", size[0], "--height", size[1],
                "--timings"]

    builds = [("vkphong", args.binary)] + ([("baseline", args.baseline)] if args.baseline else [])
    variants = []
    for label, binary in builds:
        variants.append(Variant(f"{label} cold", capture(binary, label), cold=True))
        variants.append(Variant(f"{label} warm", capture(binary, label), cold=False))
    variants.append(Variant("vkphong warm, no vkphong cache", capture(args.binary, "vkphong"), cold=False,
                            env={"VKPHONG_PIPELINE_CACHE": "0"}))
    ours, theirs = gl_programs
    for state in ("cold", "warm"):
        variants.append(Variant(f"OSMesa {state}", [ours, out_dir / "gl.png", *size], cold=state == "cold"))
        variants.append(Variant(f"OSMesa {state}, harness's PNG", [theirs, out_dir / "gl_harness.png", *size],
                                cold=state == "cold"))
    return variants


def report(variants, args):
    med = {v.name: statistics.median(v.walls) for v in variants}
    print(f"\n{args.scene.name} at {args.size[0]} x {args.size[1]}, LP_NUM_THREADS={args.threads}, "
          f"VK_ICD_FILENAMES={os.environ.get('VK_ICD_FILENAMES', '(unset)')}, load average "
          f"{os.getloadavg()[0]:.2f}, medians of {args.runs} (wall time, spawn to exit; CPU, user + system):\n")
    print(f"  {'variant':34s} {'median':>9s} {'min':>9s} {'CPU':>9s} {'peak RSS':>10s} {'/ OSMesa':>9s} "
          f"{'/ harness':>9s}")
    for v in variants:
        state = "cold" if v.cold else "warm"
        ours, theirs = med[f"OSMesa {state}"], med[f"OSMesa {state}, harness's PNG"]
        print(f"  {v.name:34s} {med[v.name] * 1e3:7.1f} ms {min(v.walls) * 1e3:7.1f} ms "
              f"{statistics.median(v.cpu) * 1e3:6.1f} ms {statistics.median(v.rss):6.1f} MiB {med[v.name] / ours:8.2f}x {med[v.name] / theirs:8.2f}x")
    if args.baseline:
        for state in ("cold", "warm"):
            cpu = {v.name: statistics.median(v.cpu) for v in variants}
            print(f"  vkphong / baseline, {state}: {med[f'vkphong {state}'] / med[f'baseline {state}']:.3f}x wall, "
                  f"{cpu[f'vkphong {state}'] / cpu[f'baseline {state}']:.3f}x CPU")
    for v in variants:
        if v.phases and v.phases[0]:
            names = list(v.phases[0])
            print(f"\n  phases of {v.name} (medians, ms): " +
                  " ".join(f"{n} {statistics.median(p.get(n, 0.0) for p in v.phases) * 1e3:.1f}" for n in names) +
                  f"; to the device {statistics.median(to_device(p) for p in v.phases) * 1e3:.1f}")


def to_device(phases):
    """Seconds from the capture's start to its device made: the phases through "device" (the
    instance and device are made while the scene loads, so this is what start-up gains)."""
    names = list(phases)
    return sum(phases[n] for n in names[:names.index("device") + 1]) if "device" in phases else 0.0


def compare_images(binary, out_dir):
    result = subprocess.run([binary, "compare", out_dir / "vkphong.png", out_dir / "gl.png", "--tolerance", "2",
                             "--max-fraction", "0.01"], capture_output=True, text=True)
    print("\n  images: " + (result.stdout + result.stderr).strip())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=11)
    parser.add_argument("--binary", default=str(ROOT / "build/vkphong"))
    parser.add_argument("--baseline", help="another vkphong binary, in the same alternation")
    parser.add_argument("--threads", type=int, default=2, help="LP_NUM_THREADS for every process")
    parser.add_argument("--scene", type=pathlib.Path, default=ROOT / "assets/scenes/robot_arm.json")
    parser.add_argument("--size", type=int, nargs=2, default=[1024, 1024], metavar=("W", "H"))
    parser.add_argument("--keep", type=pathlib.Path, help="keep the images and the GL program here")
    parser.add_argument("--cc", default=os.environ.get("CC", "cc"))
    args = parser.parse_args()
    if args.runs < 1:
        parser.error("--runs must be at least 1")
    for binary in filter(None, [args.binary, args.baseline]):
        if not os.access(binary, os.X_OK):
            parser.error(f"{binary}: not an executable (build it: cmake --build --preset default --target vkphong)")

    scratch = pathlib.Path(tempfile.mkdtemp(prefix="vkphong-startup-"))
    runtime = scratch / "xdg-runtime"
    runtime.mkdir(mode=0o700)
    out_dir = args.keep or scratch
    out_dir.mkdir(parents=True, exist_ok=True)
    base_env = dict(os.environ, LP_NUM_THREADS=str(args.threads), XDG_RUNTIME_DIR=str(runtime))
    base_env.pop("VKPHONG_PIPELINE_CACHE", None)
    try:
        variants = variants_for(args, out_dir, build_gl_programs(args.binary, args.scene, out_dir, args.cc))
        for v in variants:  # the warm-up: fills each warm variant's own caches
            v.warm_home = pathlib.Path(tempfile.mkdtemp(prefix="warm-", dir=scratch))
            v.run(base_env, scratch, record=False)
        compare_images(args.binary, out_dir)
        for round_ in range(args.runs):
            shift = round_ % len(variants)  # each variant runs first as often as the others
            for v in variants[shift:] + variants[:shift]:
                v.run(base_env, scratch)
        report(variants, args)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
