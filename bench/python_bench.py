#!/usr/bin/python3
"""The Python module against the CLI batch, VTK and moderngl (issue 22's benchmark), in one command.

1. Batch: a 240-frame sweep of the robot arm (theta -180..180) at 512x512, alternating A/B:
     A  vkphong capture robot_arm.json --sweep theta=-180:180:240 --width 512 --height 512 -o - > /dev/null
     B  a Python process: r = vkphong.Renderer(512, 512); for ... in r.frames(scene, sweep=...): hold the frame
   Two ratios, both Python over CLI frames/s: "whole process" (spawn to exit, both sides: like for like)
   and "loop" (Python: first r.frames() call to the last frame held; CLI: its --timings "frames"
   phase, which is the renderer set-up plus all frames, also like for like). Before the timing the
   frames 0, 97 and 239 of both are compared byte for byte (sha256 of the RGBA bytes).
2. Orbit: two tori (3500 and 1,000,000 triangles, bench/model_bench.py's OBJ writer, then
   `assimp export in.obj out.glb`) at 512x512, the camera orbiting the model (one full turn
   of azimuth over the frames, 30 degrees of elevation, fovy 30), a fresh (H, W, 4) uint8 NumPy
   array per frame, each peer in its own Python child process:
     vkphong   vkphong.load(GLB); r.render(scene, camera={eye moving...}) in a loop
     VTK       vtkGLTFImporter(GLB) into an offscreen vtkRenderWindow (SetOffScreenRendering(1), under
               one Xvfb), vtkWindowToImageFilter -> vtk.util.numpy_support each frame
     moderngl  if a standalone context works (probed: default, backend="egl", default under Xvfb):
               the same triangles (the OBJ parsed with NumPy), a Phong-diffuse shader into a
               512x512 FBO, fbo.read() into NumPy each frame
   frames/s after --warmup frames (excluded), peak RSS of each child (GNU time's %M), ratios.

All render on llvmpipe/lavapipe with LP_NUM_THREADS=--threads (default 2), printed.

    bench/python_bench.py [--runs N] [--frames N] [--large-frames N] [--warmup N] [--threads T]
                          [--binary build/vkphong] [--module-dir build/python] [--quick] [--keep DIR]

--keep DIR saves the first frame of each peer (and of the batch) there as PNG, to look at.
--quick: few frames and one run, a smoke test of the whole command.
"""
import contextlib
import hashlib
import json
import math
import os
import pathlib
import struct
import sys
import time
import zlib

# A child (one peer's process, `python_bench.py --child SPEC`) imports no more than a user's
# script would (these cost about 20 ms of a process's start here); the parent imports the rest.
CHILD = __name__ == "__main__" and len(sys.argv) == 3 and sys.argv[1] == "--child"
if not CHILD:
    import argparse
    import shutil
    import signal
    import statistics
    import subprocess
    import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENE = ROOT / "assets" / "scenes" / "robot_arm.json"
SIZE = 512
LAVAPIPE_ICD = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
CHECK_FRAMES = (0, 97, 239)  # of the 240-frame sweep (clamped to the sweep's length)

# The orbit, the same for every peer: around the torus's axis (z), looking at the origin.
ORBIT_DISTANCE, ORBIT_ELEVATION, ORBIT_FOVY = 5.5, 30.0, 30.0


def orbit_eye(k, count):
    a = 2 * math.pi * k / count
    e = math.radians(ORBIT_ELEVATION)
    return (ORBIT_DISTANCE * math.cos(e) * math.cos(a), ORBIT_DISTANCE * math.cos(e) * math.sin(a),
            ORBIT_DISTANCE * math.sin(e))


def write_png(path, rgba):
    """An (H, W, 4) uint8 array, top row first, as an 8-bit RGBA PNG (no PIL in Debian's python3 here)."""
    h, w, _ = rgba.shape
    raw = b"".join(b"\0" + rgba[y].tobytes() for y in range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


# --------------------------------------------------------------------------------------------
# Children: each peer runs in its own process (python_bench.py --child SPEC.json) and writes
# its figures as JSON to spec["result"].


def child_frames(spec):
    """The batch through the module: r.frames over the sweep, every frame held, then dropped."""
    t_start = time.perf_counter()
    import numpy  # noqa: F401 (as a user's script would, before its first array)
    t_numpy = time.perf_counter()
    sys.path.insert(0, spec["module_dir"])
    import vkphong
    t_import = time.perf_counter()
    r = vkphong.Renderer(SIZE, SIZE)
    t_renderer = time.perf_counter()
    scene = vkphong.load(spec["scene"])
    t_load = time.perf_counter()
    hashes, count, first = {}, 0, None
    check = set(spec.get("check", ()))
    t0 = time.perf_counter()
    for index, values, arrays in r.frames(scene, sweep={"theta": (-180.0, 180.0, spec["frames"])}):
        color = arrays["color"]  # the frame is held here; the next one renders meanwhile
        if index in check:
            hashes[index] = hashlib.sha256(color.tobytes()).hexdigest()
        if count == 0 and spec.get("keep"):
            first = color
        count += 1
    t1 = time.perf_counter()
    if first is not None:
        write_png(spec["keep"], first)
    return {"frames": count, "loop": t1 - t0, "numpy": t_numpy - t_start, "import": t_import - t_numpy, "renderer": t_renderer - t_import,
            "load": t_load - t_renderer, "hashes": hashes, "device": r.device_name, "driver": r.driver}


def timed_loop(draw, frames, warmup, keep):
    """draw(k, count) -> (H, W, 4) uint8 array. Returns (frames/s over the frames after warmup,
    seconds of the first frame); the first frame is saved to keep."""
    count = warmup + frames
    t = time.perf_counter()
    first = draw(0, count)
    first_s = time.perf_counter() - t
    assert first.shape == (SIZE, SIZE, 4) and first.dtype.name == "uint8", (first.shape, first.dtype)
    if keep:
        write_png(keep, first)
    for k in range(1, warmup):
        draw(k, count)
    t0 = time.perf_counter()
    for k in range(warmup, count):
        draw(k, count)
    return frames / (time.perf_counter() - t0), first_s


def child_vkphong_orbit(spec):
    t_start = time.perf_counter()
    sys.path.insert(0, spec["module_dir"])
    import numpy  # noqa: F401
    import vkphong
    r = vkphong.Renderer(SIZE, SIZE)
    scene = vkphong.load(spec["model"])
    setup = time.perf_counter() - t_start

    def draw(k, count):
        return r.render(scene, camera={"eye": orbit_eye(k, count), "center": (0.0, 0.0, 0.0), "up": (0.0, 0.0, 1.0),
                                       "fovy": ORBIT_FOVY})["color"]

    fps, first = timed_loop(draw, spec["frames"], spec["warmup"], spec.get("keep"))
    return {"fps": fps, "setup": setup, "first": first, "device": r.device_name}


def child_vtk_orbit(spec):
    t_start = time.perf_counter()
    import numpy as np
    import vtk
    from vtk.util import numpy_support
    vtk.vtkObject.GlobalWarningDisplayOff()  # the loader warns about assimp's glTF extensions
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(SIZE, SIZE)
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(0.1, 0.1, 0.12)
    window.AddRenderer(renderer)
    importer = vtk.vtkGLTFImporter()
    importer.SetFileName(spec["model"])
    importer.SetRenderWindow(window)
    importer.Update()
    actors = renderer.GetActors().GetNumberOfItems()
    if actors < 1:
        raise RuntimeError(f"vtkGLTFImporter made no actors from {spec['model']}")
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGBA()
    grab.ReadFrontBufferOff()
    camera = renderer.GetActiveCamera()
    setup = time.perf_counter() - t_start

    def draw(k, count):
        camera.SetPosition(*orbit_eye(k, count))
        camera.SetFocalPoint(0.0, 0.0, 0.0)
        camera.SetViewUp(0.0, 0.0, 1.0)
        camera.SetViewAngle(ORBIT_FOVY)
        renderer.ResetCameraClippingRange()
        window.Render()
        grab.Modified()
        grab.Update()
        image = grab.GetOutput()
        w, h, _ = image.GetDimensions()
        pixels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 4)
        return np.flipud(pixels).copy()  # GL's bottom row first; a fresh array, as vkphong's

    fps, first = timed_loop(draw, spec["frames"], spec["warmup"], spec.get("keep"))
    device = next((line.split(":", 1)[1].strip() for line in window.ReportCapabilities().splitlines()
                   if line.startswith("OpenGL renderer string")), "?")
    return {"fps": fps, "setup": setup, "first": first, "device": device, "vtk": vtk.vtkVersion.GetVTKVersion()}


def read_obj(path):
    """The torus OBJ that write_torus makes (a comment, "o", then all "v", all "vn", all
    "f a//a b//b c//c" lines, one index for both) as (positions float32 (N, 3), normals
    float32 (N, 3), triangles uint32 (M, 3)); parsed a section at a time with NumPy, so
    this process holds the file's text and little else while parsing."""
    import numpy as np
    data = pathlib.Path(path).read_bytes()
    v, vn, f = data.index(b"\nv "), data.index(b"\nvn "), data.index(b"\nf ")

    def numbers(text, dtype):  # the separator " " matches any run of white space, newlines too
        return np.fromstring(text, dtype=dtype, sep=" ")

    positions = numbers(data[v:vn].replace(b"\nv ", b"\n"), np.float32).reshape(-1, 3)
    normals = numbers(data[vn:f].replace(b"\nvn ", b"\n"), np.float32).reshape(-1, 3)
    faces = data[f:].replace(b"\nf ", b"\n").replace(b"//", b" ")
    del data
    faces = numbers(faces, np.int64).reshape(-1, 6)
    if not (faces[:, 0::2] == faces[:, 1::2]).all():
        raise ValueError(f"{path}: a face with different position and normal indices")
    return positions, normals, (faces[:, 0::2] - 1).astype(np.uint32)


def look_at(eye, center, up):
    import numpy as np
    eye, center, up = (np.asarray(x, dtype=np.float64) for x in (eye, center, up))
    f = center - eye
    f /= np.linalg.norm(f)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.identity(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fovy, aspect, near, far):
    import numpy as np
    t = 1.0 / math.tan(math.radians(fovy) / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = t / aspect, t
    m[2, 2], m[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


MGL_VERTEX = """
#version 330
uniform mat4 mvp;
uniform mat4 view;
in vec3 in_position;
in vec3 in_normal;
out vec3 eye_normal;
void main() {
    eye_normal = mat3(view) * in_normal;  // the model matrix is the identity
    gl_Position = mvp * vec4(in_position, 1.0);
}
"""
MGL_FRAGMENT = """
#version 330
in vec3 eye_normal;
out vec4 color;
void main() {
    // Phong's diffuse term, a headlight (towards the eye, +z in eye space), plus ambient.
    vec3 n = normalize(eye_normal);
    float diffuse = max(dot(n, vec3(0.0, 0.0, 1.0)), 0.0);
    color = vec4(vec3(0.1) + vec3(0.8) * diffuse, 1.0);
}
"""


def moderngl_context(how):
    import moderngl
    return moderngl.create_standalone_context(**({"backend": "egl"} if how == "egl" else {}))


def child_moderngl_probe(spec):
    """Which standalone contexts work here: the default without a display, EGL, the default under Xvfb."""
    out = {}
    for how in spec["ways"]:
        try:
            ctx = moderngl_context(how)
            out[how] = {"ok": True, "renderer": ctx.info["GL_RENDERER"], "version": ctx.version_code}
            ctx.release()
        except Exception as e:  # noqa: BLE001 (what it says is the finding)
            out[how] = {"ok": False, "error": f"{type(e).__name__}: {e}"}
    return out


def child_moderngl_orbit(spec):
    t_start = time.perf_counter()
    import numpy as np
    positions, normals, triangles = read_obj(spec["obj"])
    ctx = moderngl_context(spec["context"])
    program = ctx.program(vertex_shader=MGL_VERTEX, fragment_shader=MGL_FRAGMENT)
    vbo = ctx.buffer(np.hstack([positions, normals]).astype("f4").tobytes())
    ibo = ctx.buffer(triangles.astype("u4").tobytes())
    vao = ctx.vertex_array(program, [(vbo, "3f 3f", "in_position", "in_normal")], index_buffer=ibo,
                           index_element_size=4)
    fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((SIZE, SIZE), components=4)],
                          depth_attachment=ctx.depth_renderbuffer((SIZE, SIZE)))
    del positions, normals, triangles
    setup = time.perf_counter() - t_start
    projection = perspective(ORBIT_FOVY, 1.0, 0.1, 100.0)

    def draw(k, count):
        view = look_at(orbit_eye(k, count), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
        program["mvp"].write((projection @ view).T.astype("f4").tobytes())  # column-major for GL
        program["view"].write(view.T.astype("f4").tobytes())
        fbo.use()
        ctx.enable(ctx.DEPTH_TEST)
        fbo.clear(0.1, 0.1, 0.12, 1.0)
        vao.render()
        pixels = np.frombuffer(fbo.read(components=4), dtype=np.uint8).reshape(SIZE, SIZE, 4)
        return np.flipud(pixels).copy()  # GL's bottom row first; a fresh array

    fps, first = timed_loop(draw, spec["frames"], spec["warmup"], spec.get("keep"))
    return {"fps": fps, "setup": setup, "first": first, "device": ctx.info["GL_RENDERER"]}


CHILDREN = {"frames": child_frames, "vkphong": child_vkphong_orbit, "vtk": child_vtk_orbit,
            "moderngl": child_moderngl_orbit, "moderngl-probe": child_moderngl_probe}


def child_main(spec_path):
    spec = json.loads(pathlib.Path(spec_path).read_text())
    result = CHILDREN[spec["kind"]](spec)
    pathlib.Path(spec["result"]).write_text(json.dumps(result))


# --------------------------------------------------------------------------------------------
# The parent: spawns the children and the CLI, times them, prints the figures.


class Bench:
    def __init__(self, args, work):
        self.args, self.work = args, work
        env = dict(os.environ, LP_NUM_THREADS=str(args.threads))
        for name in [n for n in env if n.startswith("SLURM_") or n == "JOB_COMPLETION_INDEX"]:
            del env[name]  # the batch must render all its frames
        if "VK_ICD_FILENAMES" not in env and os.path.exists(LAVAPIPE_ICD):
            env["VK_ICD_FILENAMES"] = LAVAPIPE_ICD
        if "XDG_RUNTIME_DIR" not in env:
            xdg = work / "xdg"
            xdg.mkdir(mode=0o700)
            env["XDG_RUNTIME_DIR"] = str(xdg)
        env.pop("DISPLAY", None)  # only VTK (and moderngl if it needs it) get the Xvfb
        self.env = env
        self.serial = 0

    def run(self, cmd, env=None, stdout=None):
        """One process under GNU time: (wall seconds spawn to exit, peak RSS MiB, stderr text). The
        peak is time's %M (the child's own), not this process's wait4 of it."""
        usage = self.work / "time.txt"
        with tempfile.TemporaryFile() as err:
            start = time.perf_counter()
            proc = subprocess.Popen(["/usr/bin/time", "-f", "%M", "-o", str(usage), *map(str, cmd)],
                                    env=env or self.env, stdout=stdout or subprocess.DEVNULL, stderr=err,
                                    start_new_session=True)
            with killed_on_exit(proc):
                proc.wait()
            wall = time.perf_counter() - start
            err.seek(0)
            text = err.read().decode(errors="replace")
        if proc.returncode != 0:
            raise RuntimeError(f"{' '.join(map(str, cmd))} failed ({proc.returncode}):\n{text}")
        return wall, int(usage.read_text().split()[-1]) / 1024.0, text

    def child(self, kind, env=None, **spec):
        """Runs `python_bench.py --child` of one kind: (wall, peak RSS MiB, its result dict)."""
        self.serial += 1
        spec = dict(spec, kind=kind, result=str(self.work / f"result-{self.serial}.json"))
        path = self.work / f"spec-{self.serial}.json"
        path.write_text(json.dumps(spec))
        wall, peak, _ = self.run([sys.executable, pathlib.Path(__file__).resolve(), "--child", path], env=env)
        return wall, peak, json.loads(pathlib.Path(spec["result"]).read_text())

    def cli_batch(self, frames):
        cmd = [self.args.binary, "capture", SCENE, "--sweep", f"theta=-180:180:{frames}", "--width", SIZE,
               "--height", SIZE, "-o", "-", "--progress", "none", "--timings"]
        wall, peak, err = self.run(cmd)
        phases = {w[1]: float(w[2]) for w in (line.split() for line in err.splitlines())
                  if len(w) == 3 and w[0] == "vkphong-timing"}
        return wall, peak, phases

    def cli_hashes(self, frames, indices):
        """sha256 of the CLI batch's raw frames at those indices (-o - read through a pipe)."""
        cmd = [self.args.binary, "capture", SCENE, "--sweep", f"theta=-180:180:{frames}", "--width", SIZE,
               "--height", SIZE, "-o", "-", "--progress", "none"]
        out, size = {}, SIZE * SIZE * 4
        with subprocess.Popen([str(c) for c in cmd], env=self.env, stdout=subprocess.PIPE,
                              start_new_session=True) as proc, killed_on_exit(proc):
            for k in range(frames):
                data = proc.stdout.read(size)
                if len(data) != size:
                    raise RuntimeError(f"the CLI batch ended at frame {k} of {frames}")
                if k in indices:
                    out[k] = hashlib.sha256(data).hexdigest()
        if proc.returncode != 0:
            raise RuntimeError(f"{' '.join(map(str, cmd))} failed ({proc.returncode})")
        return out


@contextlib.contextmanager
def killed_on_exit(proc):
    """Kills the process group of proc (GNU time and the peer under it) when the block is left
    by an exception (^C, SIGTERM, an error), so no peer outlives the bench."""
    try:
        yield proc
    except BaseException:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()
        raise


def med(values):
    return statistics.median(values)


def batch_part(bench, args):
    frames = args.frames
    check = sorted({min(k, frames - 1) for k in CHECK_FRAMES})
    keep = str(pathlib.Path(args.keep) / "batch-python-frame0.png") if args.keep else None
    # The check run doubles as the warm-up of both sides (file cache, lavapipe's shader cache).
    _, _, py = bench.child("frames", module_dir=args.module_dir, scene=str(SCENE), frames=frames, check=check,
                           keep=keep)
    cli = bench.cli_hashes(frames, set(check))
    same = all(py["hashes"].get(str(k)) == cli[k] for k in check)
    print(f"  device: {py['device']} ({py['driver']}); r.frames yielded {py['frames']} frames")
    print(f"  frames {', '.join(map(str, check))} of r.frames and of the CLI's raw stdout: "
          f"{'byte for byte equal' if same else 'DIFFER'} (sha256)")
    if not same:
        for k in check:
            print(f"    frame {k}: python {py['hashes'].get(str(k))}  cli {cli[k]}")
    bench.cli_batch(frames)

    cli_runs, py_runs = [], []
    for round_ in range(args.runs):
        for side in (("cli", "py") if round_ % 2 == 0 else ("py", "cli")):
            if side == "cli":
                cli_runs.append(bench.cli_batch(frames))
            else:
                py_runs.append(bench.child("frames", module_dir=args.module_dir, scene=str(SCENE), frames=frames))
    c_wall, c_peak = med(r[0] for r in cli_runs), med(r[1] for r in cli_runs)
    c_loop = med(r[2]["frames"] for r in cli_runs)
    p_wall, p_peak = med(r[0] for r in py_runs), med(r[1] for r in py_runs)
    p_loop = med(r[2]["loop"] for r in py_runs)
    p_numpy, p_import, p_renderer, p_load = (med(r[2][k] for r in py_runs)
                                             for k in ("numpy", "import", "renderer", "load"))
    print(f"\n  {frames} frames, medians of {args.runs} alternating runs after one warm-up each; "
          f"load average {os.getloadavg()[0]:.2f}")
    print(f"  {'':44} {'seconds':>8} {'frames/s':>9} {'peak RSS':>10}")
    print(f"  {'CLI batch, whole process (-o - > /dev/null)':44} {c_wall:8.3f} {frames / c_wall:9.1f} "
          f"{c_peak:6.1f} MiB")
    print(f"  {'Python r.frames, whole process':44} {p_wall:8.3f} {frames / p_wall:9.1f} {p_peak:6.1f} MiB")
    print(f"  {'CLI batch, --timings frames phase':44} {c_loop:8.3f} {frames / c_loop:9.1f}")
    print(f"  {'Python, first frames() call to last frame':44} {p_loop:8.3f} {frames / p_loop:9.1f}")
    print(f"  Python process before the loop (medians): import numpy {p_numpy * 1e3:.0f} ms, import vkphong "
          f"{p_import * 1e3:.0f} ms, Renderer() "
          f"{p_renderer * 1e3:.0f} ms, load {p_load * 1e3:.1f} ms")
    print("  every run, seconds: CLI whole " + " ".join(f"{r[0]:.3f}" for r in cli_runs)
          + "; Python whole " + " ".join(f"{r[0]:.3f}" for r in py_runs)
          + "; CLI frames phase " + " ".join(f"{r[2]['frames']:.3f}" for r in cli_runs)
          + "; Python loop " + " ".join(f"{r[2]['loop']:.3f}" for r in py_runs))
    print(f"  ratio Python / CLI frames/s, whole process against whole process: {c_wall / p_wall:.2f}x "
          f"(target >= 0.9x)")
    print(f"  ratio Python / CLI frames/s, loop against the CLI's frames phase:  {c_loop / p_loop:.2f}x")
    return {"frames": frames, "same": same, "cli_wall": c_wall, "py_wall": p_wall, "cli_loop": c_loop,
            "py_loop": p_loop, "cli_peak": c_peak, "py_peak": p_peak}


def make_models(work):
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    from model_bench import write_torus
    models = []
    for name, around, across in (("torus_small", 50, 35), ("torus_1m", 1000, 500)):
        obj = work / f"{name}.obj"
        write_torus(obj, around, across)
        glb = work / f"{name}.glb"
        subprocess.run(["assimp", "export", str(obj), str(glb)], check=True, stdout=subprocess.DEVNULL)
        models.append((name, 2 * around * across, obj, glb))
    return models


def orbit_part(bench, args, models, display, mgl_way):
    xvfb_env = dict(bench.env, DISPLAY=display)
    peers = ["vkphong", "vtk", *(["moderngl"] if mgl_way else [])]
    rows = []
    for name, triangles, obj, glb in models:
        frames = args.frames if triangles < 100000 else args.large_frames
        base = {"module_dir": args.module_dir, "model": str(glb), "obj": str(obj), "frames": frames,
                "warmup": args.warmup, "context": mgl_way}
        envs = {"vkphong": None, "vtk": xvfb_env,
                "moderngl": xvfb_env if mgl_way == "xvfb" else None}
        results = {p: [] for p in peers}
        for round_ in range(args.runs):
            turn = round_ % len(peers)
            for peer in peers[turn:] + peers[:turn]:
                keep = (str(pathlib.Path(args.keep) / f"{name}-{peer}-frame0.png")
                        if args.keep and round_ == 0 else None)
                results[peer].append(bench.child(peer, env=envs[peer], keep=keep, **base))
        fig = {p: {"fps": med(r[2]["fps"] for r in rs), "peak": med(r[1] for r in rs), "wall": med(r[0] for r in rs),
                   "setup": med(r[2]["setup"] for r in rs), "first": med(r[2]["first"] for r in rs)}
               for p, rs in results.items()}
        rows.append((name, triangles, glb.stat().st_size, frames, fig))
        if len(rows) == 1:
            devices = {p: rs[0][2]["device"] for p, rs in results.items()}
            if "vtk" in results:
                devices["vtk"] = f"VTK {results['vtk'][0][2]['vtk']}, GL on {devices['vtk']}"
            print("  devices: " + "; ".join(f"{p} {d}" for p, d in devices.items()))
        print(f"\n  {name}: {triangles} triangles (GLB {glb.stat().st_size >> 10} KiB), {frames} timed frames "
              f"after {args.warmup} warm-up frames, medians of {args.runs} runs (peers rotating); "
              f"load average {os.getloadavg()[0]:.2f}")
        print(f"  {'peer':10} {'frames/s':>9} {'ms/frame':>9} {'peak RSS':>11} {'set-up':>8} {'1st frame':>9} "
              f"{'process':>8}")
        for p in peers:
            f = fig[p]
            print(f"  {p:10} {f['fps']:9.1f} {1e3 / f['fps']:9.1f} {f['peak']:7.1f} MiB {f['setup'] * 1e3:5.0f} ms "
                  f"{f['first'] * 1e3:6.0f} ms {f['wall']:7.2f}s")
        print("  every run, frames/s: " + "; ".join(p + " " + " ".join(f"{r[2]['fps']:.1f}" for r in rs)
                                                 for p, rs in results.items()))
        v = fig["vkphong"]
        for p in peers[1:]:
            print(f"  vkphong / {p}: frames/s {v['fps'] / fig[p]['fps']:.2f}x"
                  f"{' (target >= 2x)' if p == 'vtk' else ''}, peak RSS {v['peak'] / fig[p]['peak']:.2f}x"
                  f"{' (target <= 1x)' if p == 'vtk' else ''}")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="alternating runs of each peer (default 5)")
    ap.add_argument("--frames", type=int, default=240,
                    help="frames of the sweep and of the small model's orbit (default 240)")
    ap.add_argument("--large-frames", type=int, default=30, help="timed frames of the 1M-triangle orbit (default 30)")
    ap.add_argument("--warmup", type=int, default=5, help="orbit frames rendered before the timing (default 5)")
    ap.add_argument("--threads", type=int, default=2, help="LP_NUM_THREADS for every peer (default 2)")
    ap.add_argument("--binary", default=str(ROOT / "build" / "vkphong"))
    ap.add_argument("--module-dir", default=str(ROOT / "build" / "python"), help="where vkphong*.so is")
    ap.add_argument("--quick", action="store_true", help="a smoke run: 24 frames, 6 of the large orbit, 1 run")
    ap.add_argument("--keep", help="save the first frame of each peer in this folder as PNG")
    args = ap.parse_args()
    import importlib.util
    missing = next((name for name in ("numpy", "vtk") if importlib.util.find_spec(name) is None), None)
    if missing:  # Debian's python3-numpy and python3-vtk9 are in /usr/bin/python3 (moderngl: a peer if present)
        system = "/usr/bin/python3"
        if os.path.realpath(sys.executable) != os.path.realpath(system) and os.access(system, os.X_OK):
            print(f"python_bench: {sys.executable} has no {missing}: running again under {system}", flush=True)
            os.execv(system, [system, str(pathlib.Path(__file__).resolve()), *sys.argv[1:]])
        sys.exit(f"python_bench: no {missing} module (Debian's python3-numpy and python3-vtk9 are needed)")
    if args.quick:
        args.frames, args.large_frames, args.warmup, args.runs = 24, 6, 2, 1
    if args.frames < 1 or args.large_frames < 1 or args.warmup < 1 or args.runs < 1:
        sys.exit("python_bench: --frames, --large-frames, --warmup and --runs must be at least 1")
    args.binary = str(pathlib.Path(args.binary).resolve())
    args.module_dir = str(pathlib.Path(args.module_dir).resolve())
    for tool in ("assimp", "Xvfb", "/usr/bin/time", args.binary):
        if not shutil.which(tool):
            sys.exit(f"python_bench: {tool} not found")
    if not list(pathlib.Path(args.module_dir).glob("vkphong*")):
        sys.exit(f"python_bench: no vkphong module in {args.module_dir} "
                 f"(cmake --build build --target vkphong_python)")
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)

    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # the cleanup below runs on SIGTERM too
    work = pathlib.Path(tempfile.mkdtemp(prefix="vkphong-python-bench-"))
    xvfb = None
    try:
        bench = Bench(args, work)
        print(f"python_bench: {SIZE} x {SIZE}, LP_NUM_THREADS={args.threads} for every peer (llvmpipe / lavapipe), "
              f"{os.cpu_count()} CPUs, {sys.executable} {sys.version.split()[0]}")
        print(f"\n1. r.frames against the CLI batch: robot_arm.json, --sweep theta=-180:180:{args.frames}")
        batch_part(bench, args)

        print("\n2. an orbit of a glTF model: vkphong r.render in a loop against VTK"
              " (and moderngl when a context works)")
        models = make_models(work)
        from model_bench import start_xvfb  # an Xvfb of its own on a free display :91-:99
        xvfb, display = start_xvfb()
        _, _, probe = bench.child("moderngl-probe", ways=["default", "egl"])
        _, _, probe_x = bench.child("moderngl-probe", env=dict(bench.env, DISPLAY=display), ways=["default"])
        probe["xvfb"] = probe_x["default"]
        for how, label in (("default", "create_standalone_context(), no display"),
                           ("egl", 'create_standalone_context(backend="egl")'),
                           ("xvfb", f"create_standalone_context() under Xvfb {display}")):
            p = probe[how]
            print(f"  moderngl {label}: " + (f"works ({p['renderer']}, GL {p['version']})" if p["ok"]
                                             else f"fails: {p['error']}"))
        mgl_way = next((how for how in ("egl", "default", "xvfb") if probe[how]["ok"]), None)
        print(f"  moderngl peer: {'the ' + mgl_way + ' context' if mgl_way else 'none (no context works)'}; "
              f"VTK {'under Xvfb ' + display}, offscreen; vkphong headless")
        orbit_part(bench, args, models, display, mgl_way)
    finally:
        if xvfb:
            xvfb.terminate()
            xvfb.wait()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    child_main(sys.argv[2]) if CHILD else main()
