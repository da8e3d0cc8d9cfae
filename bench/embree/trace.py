"""Embree 4 (through embreex) on the mesh and rays `raytree bench-rays --export DIR` wrote:
closest hit (rtcIntersect1) for every ray set, any hit (rtcOccluded1) for the random one, on
two threads (embreex releases the GIL while it traces), best of REPEAT. Prints one line per
figure in the same form as `raytree bench-rays`.

    usage: python trace.py DIR [REPEAT]"""
import sys
import threading
import time

import numpy as np
from embreex import rtcore_scene as rtcs
from embreex.mesh_construction import TriangleMesh

THREADS = 2


def load(d):
    pos = np.fromfile(f"{d}/positions.f64", dtype="<f8").reshape(-1, 3).astype(np.float32)
    tri = np.fromfile(f"{d}/triangles.u32", dtype="<u4").reshape(-1, 3).astype(np.int32)
    return pos, tri


def best_rate(scene, o, d, query, repeat):
    parts = np.array_split(np.arange(len(o)), THREADS)
    chunks = [(np.ascontiguousarray(o[p]), np.ascontiguousarray(d[p])) for p in parts]
    best, hits = float("inf"), 0
    for _ in range(repeat):
        out = [None] * THREADS

        def work(k):
            out[k] = scene.run(chunks[k][0], chunks[k][1], query=query)

        t = time.perf_counter()
        threads = [threading.Thread(target=work, args=(k,)) for k in range(THREADS)]
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        best = min(best, time.perf_counter() - t)
        hits = int(sum((np.asarray(x) >= 0).sum() if query == "INTERSECT" else (np.asarray(x) != 0).sum() for x in out))
    return len(o) / best, hits


def main():
    d = sys.argv[1]
    repeat = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    pos, tri = load(d)
    t = time.perf_counter()
    scene = rtcs.EmbreeScene()
    TriangleMesh(scene, pos, tri)
    # The build happens at the first query (commit).
    scene.run(np.zeros((1, 3), np.float32), np.array([[0, 0, 1]], np.float32))
    print(f"embree: {len(tri)} triangles, scene built in {time.perf_counter() - t:.3f} s, {THREADS} threads, best of {repeat}")
    for name in ("camera", "random"):
        rays = np.fromfile(f"{d}/rays-{name}.f64", dtype="<f8").reshape(-1, 6).astype(np.float32)
        o, dirs = rays[:, :3], rays[:, 3:]
        rate, hits = best_rate(scene, o, dirs, "INTERSECT", repeat)
        print(f"{name}_closest_mrays {rate / 1e6:.3f} (hits {hits} of {len(o)})")
        if name == "random":
            rate, _ = best_rate(scene, o, dirs, "OCCLUDED", repeat)
            print(f"{name}_any_mrays {rate / 1e6:.3f}")


if __name__ == "__main__":
    main()
