#!/usr/bin/env python3
"""Import + capture of a large model: vkphong against f3d, in one command.

Writes two tori (a ~7,000-line OBJ and a ~1,000,000-triangle OBJ, both with normals,
deterministically) into a temporary folder, converts each to GLB with Debian's assimp
(`assimp export in.obj out.glb`; gltfpack is not packaged in Debian), then times, for
each of the four files, N runs of each tool, alternating A/B:

    vkphong capture MODEL -o out.png --width 1024 --height 1024 --timings
    f3d --output=out.png --resolution=1024,1024 MODEL      (under one Xvfb, on Mesa GL)

Wall time (spawn to exit) and peak RSS (GNU time's %M) of each process, medians per
tool and model, and the ratios vkphong/f3d. Both render on llvmpipe: LP_NUM_THREADS is
set for both (default 2). Needs f3d, GNU time and Xvfb: scripts/install-deps.sh --model-bench.

    bench/model_bench.py [--runs N] [--binary build/vkphong] [--threads T] [--keep DIR]
                         [--baseline OTHER_VKPHONG]

--keep DIR keeps the last PNG of each tool and model there, to look at. --baseline runs
a second vkphong binary (an older build) in the same alternation, for an A/B of a change.
"""
import argparse
import math
import os
import pathlib
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
SIZE = 1024


def write_torus(path: pathlib.Path, around: int, across: int):
    """A torus of 2 * around * across triangles with one normal per vertex, around the z
    axis (f3d's default view looks down -z, vkphong's fitted one from above and in front);
    the same bytes on every run (fixed formatting of closed-form values). Written line by
    line: this process stays small (see run())."""
    R, r = 1.0, 0.35

    def ring(scale_r):
        for i in range(around):
            u = 2 * math.pi * i / around
            cu, su = math.cos(u), math.sin(u)
            for j in range(across):
                v = 2 * math.pi * j / across
                cv, sv = math.cos(v), math.sin(v)
                yield (R * scale_r + r * cv) * cu, (R * scale_r + r * cv) * su, r * sv

    with path.open("w") as f:
        f.write(f"# torus {around} x {across}: {2 * around * across} triangles\no torus\n")
        for x, y, z in ring(1.0):
            f.write(f"v {x:.6f} {y:.6f} {z:.6f}\n")
        for x, y, z in ring(0.0):  # R = 0: what is left is the unit normal times r
            f.write(f"vn {x / r:.6f} {y / r:.6f} {z / r:.6f}\n")
        for i in range(around):
            for j in range(across):
                a = i * across + j + 1
                b = ((i + 1) % around) * across + j + 1
                c = ((i + 1) % around) * across + (j + 1) % across + 1
                d = i * across + (j + 1) % across + 1
                # Counter-clockwise seen from outside.
                f.write(f"f {a}//{a} {b}//{b} {c}//{c}\nf {a}//{a} {c}//{c} {d}//{d}\n")


def run(cmd, env, scratch: pathlib.Path):
    """Runs one process under GNU time; (wall seconds, peak RSS MiB, stderr text). The
    peak comes from time's %M, not from this process's wait4: a child forked from here
    starts with this process's peak RSS as its own (Linux keeps the larger of the two
    over exec), and a Python process can be larger than the program it runs."""
    usage = scratch / "time.txt"
    with tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        proc = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", str(usage), *map(str, cmd)], env=env,
                              stdout=subprocess.DEVNULL, stderr=err)
        wall = time.perf_counter() - start
        err.seek(0)
        text = err.read().decode(errors="replace")
    if proc.returncode != 0:
        sys.exit(f"model_bench: {' '.join(map(str, cmd))} failed ({proc.returncode}):\n{text}")
    return wall, int(usage.read_text().split()[-1]) / 1024.0, text


def phases_of(stderr: str):
    phases = {}
    for line in stderr.splitlines():
        words = line.split()
        if len(words) == 3 and words[0] == "vkphong-timing":
            phases[words[1]] = float(words[2])
    return phases


def start_xvfb():
    for n in range(91, 100):
        if not os.path.exists(f"/tmp/.X{n}-lock") and not os.path.exists(f"/tmp/.X11-unix/X{n}"):
            xvfb = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            for _ in range(100):
                if os.path.exists(f"/tmp/.X11-unix/X{n}"):
                    return xvfb, f":{n}"
                time.sleep(0.05)
            xvfb.kill()
    sys.exit("model_bench: could not start Xvfb on :91-:99")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--binary", default=str(ROOT / "build" / "vkphong"))
    ap.add_argument("--threads", default="2", help="LP_NUM_THREADS for both tools")
    ap.add_argument("--keep", help="keep the last PNG of each tool and model in this folder")
    ap.add_argument("--baseline", help="another vkphong binary to time in the same alternation (A/B)")
    args = ap.parse_args()
    for tool in ("f3d", "assimp", "Xvfb", "/usr/bin/time"):
        if not shutil.which(tool):
            sys.exit(f"model_bench: {tool} not found (scripts/install-deps.sh --model-bench)")

    work = pathlib.Path(tempfile.mkdtemp(prefix="vkphong-model-bench-"))
    xvfb = None
    try:
        models = []
        for name, around, across in (("torus_small", 50, 35), ("torus_1m", 1000, 500)):
            obj = work / f"{name}.obj"
            write_torus(obj, around, across)
            glb = work / f"{name}.glb"
            subprocess.run(["assimp", "export", str(obj), str(glb)], check=True, stdout=subprocess.DEVNULL)
            lines = sum(1 for _ in obj.open())
            models += [(obj, f"{2 * around * across} triangles, {lines} lines, {obj.stat().st_size >> 10} KiB"),
                       (glb, f"{glb.stat().st_size >> 10} KiB, from assimp")]

        xvfb, display = start_xvfb()
        env = dict(os.environ, LP_NUM_THREADS=args.threads)
        f3d_env = dict(env, DISPLAY=display)
        print(f"model_bench: {SIZE} x {SIZE}, {args.runs} runs of each tool per model, alternating, after one "
              f"warm-up each; LP_NUM_THREADS={args.threads} for both; f3d under Xvfb {display} (Mesa GL, llvmpipe)")
        rows = []
        for model, what in models:
            binaries = {"vkphong": args.binary, **({"baseline": args.baseline} if args.baseline else {})}
            outs = {tool: work / f"{model.stem}-{model.suffix[1:]}-{tool}.png" for tool in (*binaries, "f3d")}
            cmds = {tool: ([binary, "capture", str(model), "-o", str(outs[tool]), "--width", str(SIZE),
                            "--height", str(SIZE), "--timings"], env) for tool, binary in binaries.items()}
            cmds["f3d"] = (["f3d", f"--output={outs['f3d']}", f"--resolution={SIZE},{SIZE}", str(model)], f3d_env)
            for tool, (cmd, e) in cmds.items():
                run(cmd, e, work)  # warm-up: the file cache, lavapipe's shader cache
            results = {tool: [] for tool in cmds}
            # A process that starts right after f3d exits pays 10-15 ms more in
            # vkCreateInstance (measured with the small models: 86-90 against 74-78 ms), so
            # each round runs f3d first and then the vkphong builds in a turning order:
            # with --baseline each follows f3d in half the rounds.
            builds = list(binaries)
            for round_ in range(args.runs):
                turn = round_ % len(builds)
                for tool in ["f3d", *builds[turn:], *builds[:turn]]:
                    cmd, e = cmds[tool]
                    results[tool].append(run(cmd, e, work))
            med = {tool: (statistics.median(r[0] for r in rs), statistics.median(r[1] for r in rs))
                   for tool, rs in results.items()}
            phases = {tool: {} for tool in binaries}
            for tool in binaries:
                for _, _, err in results[tool]:
                    for k, v in phases_of(err).items():
                        phases[tool].setdefault(k, []).append(v)
            rows.append((model.name, what, med,
                         {tool: {k: statistics.median(v) for k, v in ph.items()} for tool, ph in phases.items()}))
            if args.keep:
                os.makedirs(args.keep, exist_ok=True)
                for out in outs.values():
                    shutil.copy(out, args.keep)

        print(f"\n{'model':18} {'vkphong time':>12} {'f3d time':>9} {'ratio':>6}   "
              f"{'vkphong RSS':>11} {'f3d RSS':>9} {'ratio':>6}")
        for name, what, med, _ in rows:
            (vt, vm), (ft, fm) = med["vkphong"], med["f3d"]
            print(f"{name:18} {vt * 1e3:9.0f} ms {ft * 1e3:6.0f} ms {vt / ft:5.2f}x   "
                  f"{vm:7.1f} MiB {fm:5.1f} MiB {vm / fm:5.2f}x")
            if "baseline" in med:
                (bt, bm) = med["baseline"]
                print(f"{'  baseline':18} {bt * 1e3:9.0f} ms {ft * 1e3:6.0f} ms {bt / ft:5.2f}x   "
                      f"{bm:7.1f} MiB {fm:5.1f} MiB {bm / fm:5.2f}x")
        print("\nmodels:")
        for name, what, _, _ in rows:
            print(f"  {name:18} {what}")
        print("\nvkphong phases (medians, ms; --timings):")
        order = ["load", "traversal", "setup", "scene", "instance", "device", "pipeline", "record", "gpu", "render",
                 "cache", "readback", "png", "teardown", "write"]
        for name, _, _, by_tool in rows:
            for tool, ph in by_tool.items():
                keys = [k for k in order if k in ph] + sorted(k for k in ph if k not in order)
                label = name if tool == "vkphong" else "  baseline"
                print(f"  {label:18} " + "  ".join(f"{k} {ph[k] * 1e3:.1f}" for k in keys))
    finally:
        if xvfb:
            xvfb.terminate()
            xvfb.wait()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
