#!/usr/bin/env python3
# Usage: python3 bench/lanes.py target/release/raytree
# Small-job latency behind the heavy jobs of its lane: a server (default settings) gets three
# jobs just under --short-job-rays, then a 64x48 one; prints the small job's time to done.
import json, subprocess, sys, time, urllib.request, socket
binary = sys.argv[1]
s = socket.socket(); s.bind(("127.0.0.1", 0)); port = s.getsockname()[1]; s.close()
srv = subprocess.Popen([binary, "serve", "--addr", f"127.0.0.1:{port}"], stderr=subprocess.DEVNULL)
base = f"http://127.0.0.1:{port}"
def req(method, path, body=None):
    r = urllib.request.Request(base + path, method=method, data=json.dumps(body).encode() if body else None, headers={"content-type": "application/json"})
    with urllib.request.urlopen(r) as f:
        return json.loads(f.read() or b"null")
for _ in range(200):
    try: req("GET", "/healthz"); break
    except Exception: time.sleep(0.05)
def scene(w, h, spp, seed):
    return {"camera": {"eye": [0, 1.5, -6], "look_at": [0, 0.8, 0], "up": [0, 1, 0], "fov_y": 45, "width": w, "height": h},
        "render": {"max_depth": 4, "samples": spp, "seed": seed}, "background": [0.3, 0.5, 0.9],
        "lights": [{"type": "point", "position": [-3, 5, -4]}],
        "materials": {"floor": {"ambient": 0.2, "diffuse": 0.8, "texture": {"type": "checker", "size": 1, "colors": [[0.8, 0.1, 0.1], [0.9, 0.9, 0.1]]}},
            "glass": {"ambient": 0, "diffuse": 0, "specular": 0.1, "shininess": 100, "transmission": 0.9, "ior": 1.5},
            "mirror": {"color": [0.8, 0.8, 0.8], "ambient": 0.05, "diffuse": 0.2, "specular": 0.7}},
        "objects": [{"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "floor"},
            {"type": "sphere", "center": [0.8, 1, 0], "radius": 1, "material": "glass"},
            {"type": "sphere", "center": [-1.4, 0.7, 1], "radius": 0.7, "material": "mirror"}]}
# Largest square-ish size under 2e8 estimated rays.
w = 64
while True:
    j = req("POST", "/v1/validate", scene(w + 16, (w + 16) * 3 // 4, 16, 0))
    if j.get("estimated_max_rays", j.get("max_rays", 0)) > 2e8: break
    w += 16
heavy = [req("POST", "/v1/renders", scene(w, w * 3 // 4, 16, seed))["id"] for seed in (1, 2, 3)]
t0 = time.time()
small = req("POST", "/v1/renders", scene(64, 48, 1, 9))["id"]
while req("GET", f"/v1/renders/{small}")["status"] != "done": time.sleep(0.02)
lat = time.time() - t0
done = [req("GET", f"/v1/renders/{h}")["status"] for h in heavy]
while req("GET", f"/v1/renders/{heavy[0]}")["status"] != "done": time.sleep(0.05)
h = req("GET", f"/v1/renders/{heavy[0]}")
print(f"heavy {w}x{w*3//4} 16 spp, est {h['estimated_max_rays']:.3g} rays, render {h['timings']['render_ms']} ms; small 64x48 done after {lat:.2f} s; heavy then {done}")
srv.terminate(); srv.wait()
