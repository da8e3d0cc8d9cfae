#!/usr/bin/env python3
# SIGTERM while a job renders, then a restart on the same --data-dir, N times: how many jobs
# that the drain let finish come back not done (rendered again). A server started with
# --shutdown-secs 30 lets each running job finish before it stops.
#   usage: python3 bench/drain.py target/release/raytree 50
import json, subprocess, sys, time, urllib.request, socket, shutil, os
binary, rounds = sys.argv[1], int(sys.argv[2])
d = os.path.join(os.environ.get('TMPDIR', '/tmp'), 'raytree-drain-probe'); shutil.rmtree(d, ignore_errors=True)
def port():
    s = socket.socket(); s.bind(('127.0.0.1', 0)); p = s.getsockname()[1]; s.close(); return p
def start():
    p = port()
    c = subprocess.Popen([binary, 'serve', '--addr', f'127.0.0.1:{p}', '--threads', '1', '--short-job-rays', '0', '--shutdown-secs', '30', '--data-dir', d], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while True:
        try:
            if urllib.request.urlopen(f'http://127.0.0.1:{p}/readyz').status == 200: return c, p
        except Exception: time.sleep(0.02)
def get(p, path):
    return json.load(urllib.request.urlopen(f'http://127.0.0.1:{p}{path}'))
bad = 0; renders = []
c, p = start()
for r in range(rounds):
    s = {"camera": {"eye": [0, 1.5, -6], "look_at": [0, 0.8, 0], "up": [0, 1, 0], "fov_y": 45, "width": 480 + r, "height": 360},
        "render": {"max_depth": 4, "samples": 6, "seed": 1},
        "background": [0.3, 0.5, 0.9],
        "lights": [{"type": "point", "position": [-3, 5, -4]}],
        "materials": {"glass": {"ambient": 0, "diffuse": 0, "specular": 0.1, "shininess": 100, "transmission": 0.9, "ior": 1.5},
            "mirror": {"color": [0.8, 0.8, 0.8], "ambient": 0.05, "diffuse": 0.2, "specular": 0.7}},
        "objects": [{"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "mirror"},
            {"type": "sphere", "center": [0.8, 1, 0], "radius": 1, "material": "glass"},
            {"type": "sphere", "center": [-1.4, 0.7, 1], "radius": 0.7, "material": "mirror"}]}
    req = urllib.request.Request(f'http://127.0.0.1:{p}/v1/renders', data=json.dumps(s).encode(), headers={'content-type': 'application/json'})
    jid = json.load(urllib.request.urlopen(req))['id']
    while get(p, f'/v1/renders/{jid}')['status'] != 'running': time.sleep(0.005)
    t = time.time(); c.terminate(); c.wait(); stop_s = time.time() - t
    c, p = start()
    v = get(p, f'/v1/renders/{jid}')
    if v['status'] != 'done': bad += 1
    renders.append((v['status'], v['timings']['render_ms'], round(stop_s, 2)))
c.kill()
print(f'{bad} of {rounds} came back not done'); print(renders)
