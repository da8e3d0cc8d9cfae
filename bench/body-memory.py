#!/usr/bin/env python3
# Peak memory of `raytree serve` per byte of request body: each body is posted once to a fresh
# server (`--max-body-bytes 200000000`, the other limits at their defaults), and the server's
# peak resident memory (VmHWM) read when the submit has answered, less its idle memory.
#   usage: python3 bench/body-memory.py target/release/raytree [LABEL-PREFIX...]
# Bodies: 1e6 instances (past the default --max-objects 100000: refused), 1e5 instances (at
# the limit), a 1.6 M-triangle mesh as JSON, and a 2 M-triangle binary PLY uploaded as a
# multipart part, accepted and then refused once read (its material unknown: what reading the
# part and the file costs, without the compiled mesh). The render itself (64x48) is not waited
# for.
import json, math, socket, struct, subprocess, sys, time, urllib.request

binary = sys.argv[1]
camera = {"eye": [0, 1.5, -2], "look_at": [0, 0, 0], "up": [0, 1, 0], "width": 64, "height": 48}


def instances(n):
    scene = {"camera": camera, "materials": {"m": {}},
             "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.01, "material": "m", "name": "s"}],
             "instances": [{"of": "s", "transform": {"translate": [i % 100 / 50 - 1, 0, i // 100 % 100 / 50 - 1]}}
                           for i in range(n)]}
    return json.dumps(scene).encode(), "application/json"


def grid(n):
    pos = [(i / n * 2 - 1, 0.1 * math.sin(9 * (i / n * 2 - 1)) * math.cos(7 * (j / n * 2 - 1)), j / n * 2 - 1)
           for j in range(n + 1) for i in range(n + 1)]
    tris = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            tris += [(a, a + n + 1, a + 1), (a + 1, a + n + 1, a + n + 2)]
    return pos, tris


def mesh_json(n):
    pos, tris = grid(n)
    scene = {"camera": camera, "materials": {"m": {}},
             "objects": [{"type": "mesh", "positions": pos, "triangles": tris, "material": "m"}]}
    return json.dumps(scene).encode(), "application/json"


def ply_multipart(n, material="m"):
    pos, tris = grid(n)
    head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(pos)}\n"
            "property float x\nproperty float y\nproperty float z\n"
            f"element face {len(tris)}\nproperty list uchar int vertex_indices\nend_header\n").encode()
    body = bytearray(head)
    for p in pos:
        body += struct.pack("<3f", *p)
    for t in tris:
        body += struct.pack("<B3i", 3, *t)
    scene = json.dumps({"camera": camera, "materials": {"m": {}},
                        "objects": [{"type": "mesh", "file": "grid.ply", "material": material}]}).encode()
    b = b"raytree-body-memory"
    out = bytearray()
    for name, filename, data in (("scene", None, scene), ("grid.ply", "grid.ply", bytes(body))):
        out += b"--" + b + b"\r\n"
        disp = f'form-data; name="{name}"' + (f'; filename="{filename}"' if filename else "")
        out += f"Content-Disposition: {disp}\r\n\r\n".encode() + data + b"\r\n"
    out += b"--" + b + b"--\r\n"
    return bytes(out), f"multipart/form-data; boundary={b.decode()}"


def kib(pid, field):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith(field):
            return int(line.split()[1])
    return 0


def measure(label, body, ctype):
    s = socket.socket(); s.bind(("127.0.0.1", 0)); port = s.getsockname()[1]; s.close()
    srv = subprocess.Popen([binary, "serve", "--addr", f"127.0.0.1:{port}", "--max-body-bytes", "200000000"],
                           stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(200):
            try:
                urllib.request.urlopen(base + "/healthz"); break
            except Exception:
                time.sleep(0.05)
        idle = kib(srv.pid, "VmRSS")
        req = urllib.request.Request(base + "/v1/renders", data=body, headers={"content-type": ctype})
        try:
            status = urllib.request.urlopen(req).status
            what = ""
        except urllib.error.HTTPError as e:
            status = e.code
            err = json.load(e)["error"]
            what = f" {err['code']} at {err['path']!r}"
        peak = kib(srv.pid, "VmHWM")
        extra = (peak - idle) * 1024
        print(f"{label}: {len(body) / 1e6:.1f} MB body -> {status}{what}; peak {peak / 1024:.0f} MiB "
              f"(idle {idle / 1024:.0f}), {extra / 1e6:.0f} MB over idle = {extra / len(body):.1f} bytes per body byte")
    finally:
        srv.terminate(); srv.wait()


for label, make in (("1e6 instances", lambda: instances(1_000_000)),
                    ("1e5 instances", lambda: instances(100_000)),
                    ("mesh JSON, 1.6M triangles", lambda: mesh_json(900)),
                    ("binary PLY part, 2M triangles", lambda: ply_multipart(1000)),
                    ("the same, its scene refused once the part is read (unknown material)",
                     lambda: ply_multipart(1000, material="no-such-material"))):
    if sys.argv[2:] and not any(label.startswith(p) for p in sys.argv[2:]):
        continue
    body, ctype = make()
    measure(label, body, ctype)
