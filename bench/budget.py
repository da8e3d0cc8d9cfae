#!/usr/bin/env python3
# Time from submit to budget_exceeded against the ray budget: nested glass balls (a ray tree
# that doubles per level, ~1e9 rays unbudgeted) on a server with --max-rays-per-job B, for a
# few B; prints seconds, rays the job reports, and microseconds per budgeted ray.
#   usage: python3 bench/budget.py target/release/raytree
import json, socket, subprocess, sys, time, urllib.request
binary = sys.argv[1]
glass = lambda ior: {"color": [1, 1, 1], "ambient": 0, "diffuse": 0, "specular": 0.5, "transmission": 0.5, "ior": ior, "fresnel": True}
scene = {"camera": {"eye": [0, 0, -4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40, "width": 32, "height": 24},
    "render": {"max_depth": 16, "min_weight": 0, "samples": 4},
    "lights": [{"type": "point", "position": [2, 3, -4]}],
    "materials": {"a": glass(1.5), "b": glass(1.8), "c": glass(1.3)},
    "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": r, "material": m} for r, m in ((1.2, "a"), (0.8, "b"), (0.4, "c"))]}
for budget in (1e6, 1e7, 1e8):
    s = socket.socket(); s.bind(("127.0.0.1", 0)); port = s.getsockname()[1]; s.close()
    srv = subprocess.Popen([binary, "serve", "--addr", f"127.0.0.1:{port}", "--max-rays-per-job", str(budget)], stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}"
    for _ in range(200):
        try: urllib.request.urlopen(base + "/healthz"); break
        except Exception: time.sleep(0.05)
    t = time.time()
    r = urllib.request.Request(base + "/v1/renders", data=json.dumps(scene).encode(), headers={"content-type": "application/json"})
    jid = json.load(urllib.request.urlopen(r))["id"]
    while True:
        v = json.load(urllib.request.urlopen(f"{base}/v1/renders/{jid}"))
        if v["status"] in ("done", "failed", "cancelled"): break
        time.sleep(0.002)
    dt = time.time() - t
    rays = sum(v["stats"]["rays"].values())
    print(f"budget {budget:.0e}: {v['status']} ({v.get('error_code')}) after {dt:.3f} s, {rays} rays reported, {1e6 * dt / budget:.3f} us per budgeted ray")
    srv.terminate(); srv.wait()
