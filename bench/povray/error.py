#!/usr/bin/env python3
"""Run time against error, raytree and POV-Ray 3.7 side by side.

The same scenes for both programs (`raytree generate --pov`, `raytree pov`), each renderer
against its own converged reference: raytree's is its uniform 256-sample render, POV-Ray's its
jittered 9×9 supersampling (+AM1 +A0 +R9, the most its method 1 takes) at twice the size, box
filtered down (324 samples a pixel). Error: RMSE of the sRGB-encoded 16-bit images in [0, 1].
Time: the best wall time of the whole command (parse, build, render, PNG) over REPS rounds (each
round runs every command of the scene once, so that the machine's slow phases fall on all), less
the same program's time for the scene at 1×1 (start-up, parsing, building), so that POV-Ray's
0.7 s of start-up does not count against it. Settings: raytree uniform 1, 4, 16, 64 samples and
adaptive (threshold, maximum); POV-Ray no anti-aliasing, method 1 (uniform jittered n×n, +A0)
and method 2 (adaptive, recursive) at several thresholds and depths. Writes a CSV, a Markdown
table with each frontier and the time ratio at matched error, and an SVG of both frontiers.

    usage: bench/povray/error.py [--size 320x240] [--reps 5] [--out bench/povray]
           (after cargo build --release; needs povray)
"""
import argparse
import json
import math
import os
import struct
import subprocess
import sys
import time
import zlib

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
BIN = os.path.join(ROOT, "target", "release", "raytree")


def read_png16(path):
    """Width, height and the channel values in [0, 1] of an 8- or 16-bit RGB(A) PNG."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert colour in (2, 6) and interlace == 0, (path, colour, interlace)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    chans = 3 if colour == 2 else 4
    bpp = chans * depth // 8
    stride = w * bpp
    out, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        if depth == 16:
            vals = struct.unpack(f">{w * chans}H", bytes(line))
            scale = 65535.0
        else:
            vals = line
            scale = 255.0
        for x in range(w):
            out.extend(vals[x * chans + k] / scale for k in range(3))
    return w, h, out


def to_linear(v):
    return v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4


def to_srgb(v):
    return v * 12.92 if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


def downsample2(w, h, px):
    """Box filter 2×2 in linear light, back to sRGB."""
    out = []
    for y in range(h // 2):
        for x in range(w // 2):
            for k in range(3):
                s = sum(to_linear(px[((2 * y + dy) * w + 2 * x + dx) * 3 + k]) for dy in (0, 1) for dx in (0, 1))
                out.append(to_srgb(s / 4))
    return out


def rmse(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)) / len(a))


def timed(cmd, reps):
    best = float("inf")
    for _ in range(reps):
        t = time.perf_counter()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        best = min(best, time.perf_counter() - t)
    return best


def pov_cmd(pov, png, w, h, aa):
    return ["povray", f"+I{pov}", f"+O{png}", f"+W{w}", f"+H{h}", "+WT2", "-D", "-V", "-GA", "+FN16"] + aa


def scenes(out, w, h):
    """(name, json path, pov path) of each scene at w×h."""
    made = []
    sf = os.path.join(out, f"sf4-{w}x{h}")
    subprocess.run([BIN, "generate", "--level", "4", "--width", str(w), "--height", str(h),
                    "-o", sf + ".json", "--pov", sf + ".pov"], check=True, stdout=subprocess.DEVNULL)
    made.append(("sphereflake-4", sf + ".json", sf + ".pov"))
    s = json.load(open(os.path.join(ROOT, "scenes", "whitted.json")))
    s["camera"]["width"], s["camera"]["height"] = w, h
    s.setdefault("render", {}).pop("adaptive", None)
    wj = os.path.join(out, f"whitted-{w}x{h}.json")
    json.dump(s, open(wj, "w"))
    subprocess.run([BIN, "pov", wj, "-o", wj[:-5] + ".pov"], check=True, stdout=subprocess.DEVNULL)
    made.append(("whitted", wj, wj[:-5] + ".pov"))
    return made


def with_render(path, dst, **render):
    s = json.load(open(path))
    r = s.setdefault("render", {})
    r.pop("adaptive", None)
    r.update(render)
    json.dump(s, open(dst, "w"))
    return dst


def one_by_one(path, dst):
    s = json.load(open(path))
    s["camera"]["width"], s["camera"]["height"] = 1, 1
    json.dump(s, open(dst, "w"))
    return dst


RT_LADDER = [("uniform", f"samples {n}", {"samples": n}) for n in (1, 4, 16, 64)] + [
    ("adaptive", f"threshold {t}, max {m}", {"adaptive": {"threshold": t, "max_samples": m}})
    for t, m in ((1.0, 4), (0.3, 4), (0.7, 8), (0.5, 8), (0.45, 8), (0.4, 8), (0.3, 8), (0.2, 8),
                 (0.1, 8), (0.3, 12), (0.2, 12), (0.2, 16), (0.1, 16), (0.1, 20), (0.1, 24),
                 (0.05, 24), (0.05, 32), (0.02, 64))
]
POV_LADDER = [("none", "-A", ["-A"])] + [
    ("method 1", f"+AM1 +A0 +J +R{n}", ["+AM1", "+A0.0", "+J", f"+R{n}"]) for n in (2, 3, 4, 6)
] + [
    ("method 2", f"+AM2 +A{t} +J +R{r}", ["+AM2", f"+A{t}", "+J", f"+R{r}"])
    for t, r in ((0.3, 2), (0.2, 2), (0.1, 2), (0.3, 3), (0.1, 3), (0.05, 3), (0.03, 3), (0.01, 3),
                 (0.03, 4), (0.01, 4))
]


def frontier(rows):
    """Indices of the rows no other row beats in both time and error."""
    keep, best = [], float("inf")
    for i in sorted(range(len(rows)), key=lambda i: (rows[i]["time"], rows[i]["rmse"])):
        if rows[i]["rmse"] < best:
            keep.append(i)
            best = rows[i]["rmse"]
    return keep


def time_at(rows, err):
    """The least frontier time reaching error `err` or lower (None if none does)."""
    ts = [r["time"] for r in rows if r["rmse"] <= err]
    return min(ts) if ts else None


def svg(results, path):
    W, H, L, B = 640, 420, 70, 50
    pts = [r for rows in results.values() for r in rows]
    tx = [math.log10(max(r["time"], 1e-3)) for r in pts]
    ey = [math.log10(max(r["rmse"], 1e-5)) for r in pts]
    x0, x1, y0, y1 = min(tx) - 0.1, max(tx) + 0.1, min(ey) - 0.1, max(ey) + 0.1
    X = lambda t: L + (math.log10(max(t, 1e-3)) - x0) / (x1 - x0) * (W - L - 20)
    Y = lambda e: H - B - (math.log10(max(e, 1e-5)) - y0) / (y1 - y0) * (H - B - 20)
    colours = {"raytree": "#1f6fb4", "povray": "#d4582a"}
    dashes = {}
    g = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
         f'<rect width="{W}" height="{H}" fill="white"/>',
         f'<line x1="{L}" y1="{H - B}" x2="{W - 10}" y2="{H - B}" stroke="black"/>',
         f'<line x1="{L}" y1="10" x2="{L}" y2="{H - B}" stroke="black"/>',
         f'<text x="{W / 2}" y="{H - 12}" text-anchor="middle">time net of start-up, s (log)</text>',
         f'<text x="16" y="{H / 2}" transform="rotate(-90 16 {H / 2})" text-anchor="middle">sRGB RMSE against own reference (log)</text>']
    for k in range(math.floor(x0), math.ceil(x1) + 1):
        for m in (1, 2, 5):
            v = m * 10 ** k
            if x0 <= math.log10(v) <= x1:
                g.append(f'<text x="{X(v):.1f}" y="{H - B + 16}" text-anchor="middle">{v:g}</text>')
    for k in range(math.floor(y0), math.ceil(y1) + 1):
        for m in (1, 2, 5):
            v = m * 10 ** k
            if y0 <= math.log10(v) <= y1:
                g.append(f'<text x="{L - 6}" y="{Y(v) + 4:.1f}" text-anchor="end">{v:g}</text>')
    styles = ["", "6,3", "2,3", "8,2,2,2"]
    for i, ((scene, prog), rows) in enumerate(sorted(results.items())):
        c = colours[prog]
        dash = dashes.setdefault(scene, styles[len(dashes) % len(styles)])
        for r in rows:
            g.append(f'<circle cx="{X(r["time"]):.1f}" cy="{Y(r["rmse"]):.1f}" r="2.5" fill="{c}" opacity="0.5"/>')
        f = [rows[j] for j in frontier(rows)]
        line = " ".join(f'{X(r["time"]):.1f},{Y(r["rmse"]):.1f}' for r in f)
        g.append(f'<polyline points="{line}" fill="none" stroke="{c}" stroke-width="2" stroke-dasharray="{dash}"/>')
        g.append(f'<line x1="{W - 210}" y1="{24 + 16 * i}" x2="{W - 180}" y2="{24 + 16 * i}" stroke="{c}" stroke-width="2" stroke-dasharray="{dash}"/>')
        g.append(f'<text x="{W - 174}" y="{28 + 16 * i}">{prog}, {scene}</text>')
    g.append("</svg>")
    open(path, "w").write("\n".join(g))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--reps", type=int, default=5)  # fewer leave the start-up's noise in
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "povray"))
    a = ap.parse_args()
    w, h = map(int, a.size.split("x"))
    work = os.path.join(ROOT, "bench", "povray", "out", "error")
    os.makedirs(work, exist_ok=True)
    results = {}
    for name, sj, sp in scenes(work, w, h):
        print(f"{name}: references", file=sys.stderr)
        ref_rt = os.path.join(work, f"{name}-rt-ref.png")
        subprocess.run([BIN, "render", with_render(sj, sj[:-5] + "-ref.json", samples=256), "-o", ref_rt,
                        "--sixteen-bit"], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        rt_ref = read_png16(ref_rt)[2]
        ref_pov = os.path.join(work, f"{name}-pov-ref.png")
        subprocess.run(pov_cmd(sp, ref_pov, 2 * w, 2 * h, ["+AM1", "+A0.0", "+J", "+R9"]), check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        pw, ph, px = read_png16(ref_pov)
        pov_ref = downsample2(pw, ph, px)
        # Every command of the scene (both start-ups, every setting of both programs) runs once
        # a round, REPS rounds, and each keeps its best: the machine's slow and fast phases
        # (minutes long) then fall on all settings alike, where REPS runs in a row left a
        # setting wholly to the phase it met.
        jobs = [("start", "raytree", None, [BIN, "render", one_by_one(sj, sj[:-5] + "-1.json"), "-o",
                                            os.path.join(work, "one-rt.png")]),
                ("start", "povray", None, pov_cmd(sp, os.path.join(work, "one-pov.png"), 1, 1, ["-A"]))]
        for i, (family, label, render) in enumerate(RT_LADDER):
            j = with_render(sj, os.path.join(work, f"rung-{i}.json"), **render)
            png = os.path.join(work, f"rung-rt-{i}.png")
            jobs.append(((family, label), "raytree", png, [BIN, "render", j, "-o", png, "--sixteen-bit"]))
        for i, (family, label, aa) in enumerate(POV_LADDER):
            png = os.path.join(work, f"rung-pov-{i}.png")
            jobs.append(((family, label), "povray", png, pov_cmd(sp, png, w, h, aa)))
        best = [float("inf")] * len(jobs)
        for r in range(a.reps):
            print(f"  round {r + 1} of {a.reps}", file=sys.stderr)
            for k, (_, _, _, cmd) in enumerate(jobs):
                best[k] = min(best[k], timed(cmd, 1))
        start = {prog: best[k] for k, (what, prog, _, _) in enumerate(jobs) if what == "start"}
        refs = {"raytree": rt_ref, "povray": pov_ref}
        for prog in ("raytree", "povray"):
            rows = []
            for k, (what, p, png, _) in enumerate(jobs):
                if p != prog or what == "start":
                    continue
                t = best[k] - start[prog]
                rows.append({"family": what[0], "setting": what[1], "time": t,
                             "rmse": rmse(read_png16(png)[2], refs[prog])})
                print(f"  {prog} {what[1]}: {t:.3f} s, {rows[-1]['rmse']:.5f}", file=sys.stderr)
            results[(name, prog)] = rows
        rt_start, pov_start = start["raytree"], start["povray"]
        print(f"  start-up: raytree {rt_start:.3f} s, povray {pov_start:.3f} s", file=sys.stderr)

    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "error.csv"), "w") as f:
        f.write("scene,program,family,setting,time_s,srgb_rmse,frontier\n")
        for (scene, prog), rows in sorted(results.items()):
            fr = set(frontier(rows))
            for i, r in enumerate(rows):
                f.write(f'{scene},{prog},{r["family"]},"{r["setting"]}",{r["time"]:.4f},{r["rmse"]:.6f},{int(i in fr)}\n')
    md = [f"Run time against error at {w}×{h}, each program against its own reference "
          f"(`bench/povray/error.py --size {a.size} --reps {a.reps}`). Frontier points only.", ""]
    for scene in sorted({s for s, _ in results}):
        md += [f"### {scene}", "", "| program | setting | time net of start-up | sRGB RMSE |", "| --- | --- | --- | --- |"]
        for prog in ("raytree", "povray"):
            rows = results[(scene, prog)]
            for j in frontier(rows):
                md.append(f'| {prog} | {rows[j]["setting"]} | {rows[j]["time"]:.3f} s | {rows[j]["rmse"]:.5f} |')
        md += ["", "At each POV-Ray frontier point, raytree's least time to reach the same error or lower:", "",
               "| POV-Ray setting | its error | its time | raytree's time | ratio |", "| --- | --- | --- | --- | --- |"]
        rt, pv = results[(scene, "raytree")], results[(scene, "povray")]
        for j in frontier(pv):
            t = time_at(rt, pv[j]["rmse"])
            ratio = f"{t / pv[j]['time']:.2f}" if t is not None and pv[j]["time"] > 0 else "—"
            md.append(f'| {pv[j]["setting"]} | {pv[j]["rmse"]:.5f} | {pv[j]["time"]:.3f} s | '
                      f'{"%.3f s" % t if t is not None else "not reached"} | {ratio} |')
        md.append("")
    open(os.path.join(a.out, "error.md"), "w").write("\n".join(md))
    svg(results, os.path.join(a.out, "error.svg"))
    print("\n".join(md))


if __name__ == "__main__":
    main()
