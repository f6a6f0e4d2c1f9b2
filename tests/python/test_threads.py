"""Two Renderer objects in two threads give the same images as one.

Each thread makes its own Renderer and renders the same list of (scene, options) jobs; a
barrier starts them together so that their device work overlaps (render() releases the
GIL). Every image must equal, byte for byte, the single-threaded render of the same job.
"""

import threading

from conftest import SCENES, assert_same_image

W, H = 80, 60
JOBS = [
    ("robot_arm.json", {}),
    ("robot_arm.json", {"set": {"theta": -75.0, "phi": 60.0}}),
    ("human_figure.json", {"shading": "phong"}),
    ("phong_gallery.json", {"shading": "blinn", "interpolation": "gouraud"}),
    ("connecting_primitives.json", {"camera": {"eye": (-4.0, 3.0, 9.0)}}),
    ("point_falloff.json", {}),
    ("robot_arm_animated.json", {"time": 2.5}),
]
ROUNDS = 3  # each thread renders the job list three times over


def start_and_join(work, count, errors):
    """work(0) .. work(count - 1) on threads of their own, all finished; none raised."""
    threads = [threading.Thread(target=work, args=(k,), daemon=True) for k in range(count)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
        assert not t.is_alive(), "a render thread did not finish in 120 s"
    assert not errors, errors


def render_jobs(vk, r, scenes, outputs=("color",)):
    out = []
    for _ in range(ROUNDS):
        for (name, options), scene in zip(JOBS, scenes):
            out.append(r.render(scene, outputs=outputs, **options))
    return out


def run_threads(vk, scenes, count, outputs=("color",), make=None):
    make = make or (lambda: vk.Renderer(W, H))
    barrier = threading.Barrier(count)
    results, errors = [None] * count, []

    def work(k):
        try:
            r = make()
            barrier.wait(timeout=60)
            results[k] = render_jobs(vk, r, scenes, outputs)
        except BaseException as e:  # noqa: B902  reported below, in the main thread
            errors.append((k, repr(e)))
            barrier.abort()

    # daemon threads and a bounded join: a renderer that deadlocks fails the test, not the run
    start_and_join(work, count, errors)
    return results


def test_two_threads_equal_one(vk):
    scenes = [vk.load(str(SCENES / name)) for name, _ in JOBS]
    single = render_jobs(vk, vk.Renderer(W, H), scenes)
    both = run_threads(vk, scenes, 2)
    for k, result in enumerate(both):
        assert len(result) == len(single)
        for j, (got, want) in enumerate(zip(result, single)):
            assert_same_image(got["color"], want["color"], "thread %d, job %d (%s %s)" % (
                k, j, JOBS[j % len(JOBS)][0], JOBS[j % len(JOBS)][1]))
    # the jobs are not all one image
    assert len({single[j]["color"].tobytes() for j in range(len(JOBS))}) == len(JOBS)


def test_two_threads_equal_one_all_outputs(vk):
    scenes = [vk.load(str(SCENES / name)) for name, _ in JOBS]
    outputs = ("color", "depth", "ids")
    single = render_jobs(vk, vk.Renderer(W, H), scenes, outputs)
    both = run_threads(vk, scenes, 2, outputs)
    for k, result in enumerate(both):
        for j, (got, want) in enumerate(zip(result, single)):
            assert_same_image(got["color"], want["color"], "thread %d job %d color" % (k, j))
            assert_same_image(got["ids"], want["ids"], "thread %d job %d ids" % (k, j))
            # NaN != NaN, so compare the bytes
            assert got["depth"].tobytes() == want["depth"].tobytes(), "thread %d job %d depth" % (k, j)


def test_two_threads_frames_equal_one(vk):
    # frames() (pipelined) in two threads at once, with samples 4 for a resolve in the mix
    scene = vk.load(str(SCENES / "robot_arm.json"))
    sweep = {"theta": (-180.0, 180.0, 12), "psi": (-60.0, 60.0, 2)}

    def frames(r):
        return [(i, dict(v), a["color"]) for i, v, a in r.frames(scene, sweep=sweep)]

    single = frames(vk.Renderer(W, H, samples=4))
    results, errors = [None, None], []
    barrier = threading.Barrier(2)

    def work(k):
        try:
            r = vk.Renderer(W, H, samples=4)
            barrier.wait(timeout=60)
            results[k] = frames(r)
        except BaseException as e:  # noqa: B902
            errors.append(repr(e))
            barrier.abort()

    start_and_join(work, 2, errors)
    for k in range(2):
        assert [f[0] for f in results[k]] == [f[0] for f in single] == list(range(24))
        for (i, v, got), (_, w, want) in zip(results[k], single):
            assert v == w
            assert_same_image(got, want, "thread %d frame %d" % (k, i))


def test_one_renderer_shared_by_two_threads(vk):
    # Beyond the contract, which gives each thread its own Renderer: render() releases the
    # GIL, so two threads can be in one Renderer at once. That may be serialised or refused
    # (a RuntimeError or vkphong.Error for the render that finds it busy), but must not
    # corrupt or crash: every render that returns gives the single-thread image.
    scenes = [vk.load(str(SCENES / name)) for name, _ in JOBS]
    single = render_jobs(vk, vk.Renderer(W, H), scenes)
    shared = vk.Renderer(W, H)
    results, refused, errors = [[], []], [], []
    barrier = threading.Barrier(2)

    def work(k):
        try:
            barrier.wait(timeout=60)
            for j in range(ROUNDS * len(JOBS)):
                name, options = JOBS[j % len(JOBS)]
                try:
                    results[k].append((j, shared.render(scenes[j % len(JOBS)], **options)["color"]))
                except (RuntimeError, vk.Error) as e:
                    refused.append(repr(e))
        except BaseException as e:  # noqa: B902
            errors.append(repr(e))

    start_and_join(work, 2, errors)
    assert sum(len(r) for r in results) > 0, "every render was refused: %s" % refused[:3]
    for k in range(2):
        for j, got in results[k]:
            assert_same_image(got, single[j]["color"], "shared renderer, thread %d job %d" % (k, j))
