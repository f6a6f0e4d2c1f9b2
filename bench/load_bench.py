#!/usr/bin/env python3
"""Scene file loading: ms per MB of scene JSON, one build against another, in one command.

Writes four scenes into a temporary folder, deterministically (the same bytes every run):

    grid_10k    100 x 100 boxes 1.5 apart under the root, one directional light,
                seen from above at about 45 degrees                    (about 1 MB)
    grid_100k   316 x 316 boxes the same way: 99,857 nodes, near the
                100,000-node limit                                     (about 10 MB)
    chain_1000  a chain 1,000 nodes deep (the depth limit), a box on each
    tree_60k    a random tree of 60,000 nodes (seeded), each with a name,
                two or three transform operations (some of them parameters),
                a box, sphere or cylinder in one of eight materials    (about 10 MB)

then times, for each scene, N runs of each build, alternating (the order turns each
round), after one warm-up each:

    vkphong capture SCENE -o OUT.png --width 64 --height 64 --timings

reading its phases before any Vulkan object exists, summed (vkphong-timing load, traversal
and setup, printed to stderr as each ends; "scene" from a build before the split): reading,
parsing and checking the file, the traversal that prepares the frame, and the checks of
the scene's transforms. The process is stopped (by its pid) once the last is printed, so
the render of 100,000 boxes is not waited for.
Medians per build and scene, ms per MB, and the ratio to the baseline are printed.

The loader alone, without capture's traversal: with --loader (build/bench/load_loop by
default, where it was built: cmake --preset bench) and --baseline-loader (the same
program, bench/load_loop.cpp, built in the other tree), the same alternation times

    load_loop SCENE 1

one scenefile::loadScene in a fresh process, as a capture's, and prints its medians,
ms per MB and minor page faults.

    bench/load_bench.py [--runs N] [--binary build/vkphong] [--baseline OTHER_VKPHONG]
                        [--loader build/bench/load_loop] [--baseline-loader OTHER_LOAD_LOOP]
                        [--threads T] [--keep DIR]

--keep DIR writes the generated scenes there (and keeps them) instead of a temporary
folder. LP_NUM_THREADS (default 2) is set for every run, though the phase timed runs
before lavapipe is loaded.
"""
import argparse
import os
import pathlib
import random
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
MB = 1_000_000

HEADER = """{
  "format": "vkphong-scene/1",
  "camera": { "eye": [%(ex)s, %(ey)s, %(ez)s], "center": [0, 0, 0], "up": [0, 1, 0],
              "fovy": 45, "near": 0.1, "far": %(far)s },
  "background": [0.1, 0.1, 0.12],
  "lighting": { "ambient": [0.2, 0.2, 0.2],
                "lights": [ { "type": "directional", "to_light": [0.3, 1, 0.5], "intensity": [0.8, 0.8, 0.8] } ] },
%(parameters)s  "materials": {
%(materials)s
  },
  "root": """

MATERIALS = ["grey", "red", "green", "blue", "gold", "white", "dark", "glass"]


def header(extent: float, parameters: str = "") -> str:
    """The scene's top: a camera above at about 45 degrees looking at the origin from
    far enough to see `extent` units across."""
    d = max(extent, 4.0)
    materials = ",\n".join(
        f'    "{name}": {{ "ka": [0.2, 0.2, 0.2], "kd": [{0.2 + 0.1 * i:.1f}, 0.5, {0.9 - 0.1 * i:.1f}] }}'
        for i, name in enumerate(MATERIALS))
    return HEADER % {"ex": 0, "ey": f"{d:.1f}", "ez": f"{d:.1f}", "far": f"{4 * d:.1f}",
                     "parameters": parameters, "materials": materials}


def write_grid(path: pathlib.Path, side: int):
    """side x side boxes 1.5 apart, centred on the origin, one node each under the root."""
    half = (side - 1) * 1.5 / 2
    with path.open("w") as f:
        f.write(header(side * 1.5))
        f.write('{\n    "name": "grid",\n    "children": [\n')
        for i in range(side):
            for j in range(side):
                comma = "," if i < side - 1 or j < side - 1 else ""
                f.write(f'{{"name":"box_{i}_{j}","transform":[{{"translate":[{i * 1.5 - half:g},0,{j * 1.5 - half:g}]}}],'
                        f'"geometry":[{{"mesh":"box","material":"grey"}}]}}{comma}\n')
        f.write("    ]\n  }\n}\n")


def write_chain(path: pathlib.Path, depth: int):
    """A chain `depth` nodes deep: each node a child of the one before, a step along x."""
    with path.open("w") as f:
        f.write(header(20.0))
        for k in range(depth):
            f.write(f'{{ "name": "link_{k}", "transform": [ {{ "translate": [0.02, 0, 0] }}, '
                    f'{{ "rotate": {{ "angle": 0.3, "axis": [0, 1, 0] }} }} ], '
                    f'"geometry": [ {{ "mesh": "box", "material": "grey", "transform": [ {{ "scale": [0.1, 0.1, 0.1] }} ] }} ]')
            f.write(', "children": [\n' if k < depth - 1 else " ")
        f.write("}" + "] }" * (depth - 1) + "\n}\n")  # the last link, then each one's children


def write_tree(path: pathlib.Path, nodes: int, seed: int = 23):
    """A random tree of `nodes` nodes: each node after the root takes a random earlier
    node as parent (so depths stay small), with a random transform and mesh."""
    rng = random.Random(seed)
    parent = [-1] + [rng.randrange(k) for k in range(1, nodes)]
    children = [[] for _ in range(nodes)]
    for k in range(1, nodes):
        children[parent[k]].append(k)
    params = '  "parameters": { "spin": { "value": 10, "min": -180, "max": 180 }, "lift": { "value": 0.5 } },\n'
    meshes = ["box", "sphere", "cylinder"]
    with path.open("w") as f:
        f.write(header(40.0, params))
        # Iterative preorder: the tree can be deep enough to exhaust Python's recursion.
        stack = [(0, 0)]  # (node, next child to write)
        while stack:
            k, c = stack.pop()
            if c == 0:
                angle = '"spin"' if rng.random() < 0.2 else f"{rng.uniform(-180, 180):.2f}"
                lift = '"-lift"' if rng.random() < 0.1 else f"{rng.uniform(-1, 1):.3f}"
                f.write(f'{{"name":"n{k}","transform":[{{"translate":[{rng.uniform(-2, 2):.2f},{lift},'
                        f'{rng.uniform(-2, 2):.2f}]}},{{"rotate":{{"angle":{angle},"axis":[0,1,0]}}}}')
                if rng.random() < 0.3:
                    f.write(f',{{"scale":[{rng.uniform(0.5, 1):.2f},{rng.uniform(0.5, 1):.2f},1]}}')
                f.write(f'],"geometry":[{{"mesh":"{rng.choice(meshes)}","material":"{rng.choice(MATERIALS)}"}}]')
                if children[k]:
                    f.write(',"children":[\n')
            if c < len(children[k]):
                if c > 0:
                    f.write(",\n")
                stack.append((k, c + 1))
                stack.append((children[k][c], 0))
            else:
                f.write("]}" if children[k] else "}")
        f.write("\n}\n")


# capture --timings' phases before any Vulkan object, in order; the last ends them. A
# build from before they were split prints them as one "scene" phase.
SCENE_PHASES = ["load", "traversal", "setup"]


def scene_phase(binary: str, scene: pathlib.Path, out: pathlib.Path, env) -> float:
    """One capture's scene phases in seconds, summed; the process is killed once they are printed."""
    cmd = [binary, "capture", str(scene), "-o", str(out), "--width", "64", "--height", "64", "--timings"]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    lines, seconds = [], 0.0
    try:
        for line in proc.stderr:
            lines.append(line)
            words = line.split()
            if len(words) == 3 and words[0] == "vkphong-timing" and words[1] in SCENE_PHASES + ["scene"]:
                seconds += float(words[2])
                if words[1] in ("scene", SCENE_PHASES[-1]):
                    return seconds
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.wait()
    sys.exit(f"load_bench: {' '.join(cmd)} printed no scene phase ({proc.returncode}):\n{''.join(lines)}")


def loader_load(binary: str, scene: pathlib.Path, env):
    """One load_loop run of one load: (seconds, minor page faults)."""
    cmd = [binary, str(scene), "1"]
    done = subprocess.run(cmd, env=env, capture_output=True, text=True)
    words = done.stdout.split()
    if done.returncode != 0 or len(words) != 3 or words[0] != "load":
        sys.exit(f"load_bench: {' '.join(cmd)} failed ({done.returncode}):\n{done.stdout}{done.stderr}")
    return float(words[1]) / 1e3, int(words[2])


def alternate(builds, runs, time_one):
    """Each build's results of `runs` runs of time_one(binary), after one warm-up each (the
    file cache), alternating: the order turns each round."""
    for binary in builds.values():
        time_one(binary)
    results = {b: [] for b in builds}
    order = list(builds)
    for round_ in range(runs):
        turn = round_ % len(order)
        for b in order[turn:] + order[:turn]:
            results[b].append(time_one(builds[b]))
    return results


def print_table(rows, builds, baseline, faults=False):
    """rows: (scene, bytes, {build: median seconds}[, {build: median faults}])."""
    print(f"\n{'scene':12} {'MB':>6}  " + "  ".join(f"{b + ' ms':>12} {'ms/MB':>6}" + (f" {'faults':>7}" if faults else "")
                                                 for b in builds) + ("   ratio" if baseline else ""))
    for name, size, med, *fault_med in rows:
        cells = "  ".join(f"{med[b] * 1e3:12.1f} {med[b] * 1e3 / (size / MB):6.1f}" +
                          (f" {fault_med[0][b]:7.0f}" if faults else "") for b in builds)
        ratio = f"   {med[builds[0]] / med[builds[1]]:.3f}x" if baseline else ""
        print(f"{name:12} {size / MB:6.2f}  {cells}{ratio}")


def checked(named):
    """The builds given (name: binary), each an executable file."""
    for name, binary in named.items():
        if not os.access(binary, os.X_OK):
            sys.exit(f"load_bench: {name} binary {binary} is not an executable file")
    return named


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--binary", default=str(ROOT / "build" / "vkphong"))
    ap.add_argument("--baseline", help="another vkphong binary timed in the same alternation (A/B)")
    default_loader = ROOT / "build" / "bench" / "load_loop"
    ap.add_argument("--loader", default=str(default_loader) if default_loader.exists() else None,
                    help="bench/load_loop.cpp built with this tree: the loader alone (default build/bench/load_loop)")
    ap.add_argument("--baseline-loader", help="bench/load_loop.cpp built with the baseline's tree")
    ap.add_argument("--threads", default="2", help="LP_NUM_THREADS")
    ap.add_argument("--keep", help="write the scenes into this folder and keep them")
    args = ap.parse_args()
    builds = checked({"vkphong": args.binary, **({"baseline": args.baseline} if args.baseline else {})})
    if args.baseline_loader and not args.loader:
        sys.exit("load_bench: --baseline-loader needs --loader (no build/bench/load_loop: cmake --preset bench)")
    loaders = checked({"loader": args.loader, **({"baseline": args.baseline_loader} if args.baseline_loader else {})}
                      if args.loader else {})

    work = pathlib.Path(args.keep) if args.keep else pathlib.Path(tempfile.mkdtemp(prefix="vkphong-load-bench-"))
    work.mkdir(parents=True, exist_ok=True)
    xdg = pathlib.Path(tempfile.mkdtemp(prefix="vkphong-load-bench-xdg-"))
    try:
        scenes = [("grid_10k", lambda p: write_grid(p, 100)), ("grid_100k", lambda p: write_grid(p, 316)),
                  ("chain_1000", lambda p: write_chain(p, 1000)), ("tree_60k", lambda p: write_tree(p, 60_000))]
        env = dict(os.environ, LP_NUM_THREADS=args.threads, XDG_RUNTIME_DIR=str(xdg))
        print(f"load_bench: capture --timings, its load + traversal + setup phases{', and load_loop' if loaders else ''}; "
              f"{args.runs} runs of each build per scene, alternating, after one warm-up each; "
              f"LP_NUM_THREADS={args.threads}; load average {os.getloadavg()[0]:.2f}")
        for group, named in (("capture", builds), ("load_loop", loaders)):
            for b, binary in named.items():
                print(f"  {group} {b + ':':9} {binary}")
        rows, loader_rows = [], []
        for name, write in scenes:
            path = work / f"{name}.json"
            write(path)
            size = path.stat().st_size
            times = alternate(builds, args.runs, lambda binary: scene_phase(binary, path, work / "out.png", env))
            rows.append((name, size, {b: statistics.median(t) for b, t in times.items()}))
            if loaders:
                loads = alternate(loaders, args.runs, lambda binary: loader_load(binary, path, env))
                loader_rows.append((name, size, {b: statistics.median(t for t, _ in r) for b, r in loads.items()},
                                    {b: statistics.median(f for _, f in r) for b, r in loads.items()}))
        print("\ncapture's scene phase (the load and prepareFrame's traversal):", end="")
        print_table(rows, list(builds), args.baseline)
        if loaders:
            print("\nthe loader alone (load_loop: scenefile::loadScene, minor page faults):", end="")
            print_table(loader_rows, list(loaders), args.baseline_loader, faults=True)
        print(f"\nload average at the end {os.getloadavg()[0]:.2f}")
    finally:
        shutil.rmtree(xdg, ignore_errors=True)
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
