#!/usr/bin/env bash
# Runs the Dockerfile's build stage without Docker (for machines without a daemon): its
# ENV, COPY and RUN lines, read from the Dockerfile itself, in a fresh copy of the build
# context, timing each RUN; then prints the binary's size. The README's container figures
# come from this.   usage: bench/docker-build-stage.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ctx=$(mktemp -d)
trap 'rm -rf "$ctx"' EXIT
python3 - "$ctx" <<'PY'
import os, pathlib, re, shutil, subprocess, sys, time
ctx = pathlib.Path(sys.argv[1])
lines = pathlib.Path("Dockerfile").read_text().replace("\\\n", " ").splitlines()
stage = []
for line in lines:
    if line.startswith("FROM"):
        if stage:
            break
        stage.append(line)
    elif stage and line.strip() and not line.lstrip().startswith("#"):
        stage.append(line.strip())
env = dict(os.environ)
for line in stage[1:]:
    op, _, arg = line.partition(" ")
    if op == "ENV":
        env.update(kv.split("=", 1) for kv in arg.split())
    elif op == "COPY":
        *srcs, dst = arg.split()
        for s in srcs:
            target = ctx / dst / (pathlib.Path(s).name if dst.endswith("/") else "")
            (shutil.copytree if pathlib.Path(s).is_dir() else shutil.copy)(s, target)
    elif op == "RUN":
        t = time.time()
        subprocess.run(["bash", "-euo", "pipefail", "-c", arg], cwd=ctx, env=env, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        print(f"RUN ({time.time() - t:.0f} s): {arg[:70]}")
binary = ctx / "target/release/raytree"
print(f"binary: {binary.stat().st_size / 1e6:.1f} MB")
PY
