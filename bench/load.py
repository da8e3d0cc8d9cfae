#!/usr/bin/env python3
"""Load test of `raytree serve` on 127.0.0.1, bounded in time and requests.

Phases, each timed:
  idle      /healthz from C client threads, nothing rendering;
  loaded    the same while heavy renders keep every core busy (a submitter keeps the queue
            topped up), with traces of a finished job's pixels and POST /v1/trace beside;
  overload  a burst of submits far past --queue-capacity: the excess must get 429 with a
            Retry-After, nothing else;
  drain     every job the server accepted (202) must end (done, or failed/cancelled with a
            reason) within a bound.
Throughout: no 5xx, no connection error, and the server's resident memory (sampled every
50 ms from /proc) stays under --rss-bound-mb. Prints a Markdown table; exits 1 if an
invariant broke.

usage: bench/load.py [--bin target/release/raytree] [--secs 20] [--clients 4]
       (stdlib only; after cargo build --release)
"""

import argparse
import http.client
import json
import os
import socket
import subprocess
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


class Tally:
    """Statuses, latencies and violations, shared by the client threads."""

    def __init__(self):
        self.lock = threading.Lock()
        self.statuses = {}
        self.latencies = {}
        self.errors = []
        self.requests = 0

    def record(self, kind, status, secs):
        with self.lock:
            self.requests += 1
            self.statuses.setdefault(kind, {}).setdefault(status, 0)
            self.statuses[kind][status] += 1
            self.latencies.setdefault(kind, []).append(secs)
            if status >= 500:
                self.errors.append(f"{kind}: HTTP {status}")

    def fail(self, what):
        with self.lock:
            self.errors.append(what)


class Client:
    """One keep-alive connection; reconnects when the server closes it (idle timeout)."""

    def __init__(self, port, tally, budget):
        self.port, self.tally, self.budget = port, tally, budget
        self.conn = None

    def request(self, kind, method, path, body=None):
        if self.tally.requests >= self.budget:
            raise StopIteration("request budget spent")
        headers = {"Content-Type": "application/json"} if body is not None else {}
        for attempt in range(2):
            if self.conn is None:
                self.conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=60)
            t0 = time.perf_counter()
            try:
                self.conn.request(method, path, body=body, headers=headers)
                r = self.conn.getresponse()
                data = r.read()
            except (http.client.RemoteDisconnected, ConnectionResetError, BrokenPipeError):
                # A kept-alive connection the server closed between requests: retry once.
                self.conn.close()
                self.conn = None
                if attempt == 1:
                    self.tally.fail(f"{kind}: connection dropped twice")
                    return None, None, b""
                continue
            except OSError as e:
                self.conn.close()
                self.conn = None
                self.tally.fail(f"{kind}: {e}")
                return None, None, b""
            self.tally.record(kind, r.status, time.perf_counter() - t0)
            if r.getheader("Connection", "").lower() == "close":
                self.conn.close()
                self.conn = None
            return r.status, r, data
        return None, None, b""


def pct(xs, p):
    xs = sorted(xs)
    if not xs:
        return float("nan")
    return xs[min(len(xs) - 1, int(p / 100 * len(xs)))]


def scene(name, width, height, samples=1, seed=0):
    s = json.load(open(os.path.join(ROOT, "scenes", name)))
    s["camera"]["width"], s["camera"]["height"] = width, height
    s.setdefault("render", {})["samples"] = samples
    s["render"]["seed"] = seed
    return json.dumps(s).encode()


_seed = [0]
_seed_lock = threading.Lock()


def heavy_scene():
    """A heavy render with a seed of its own: a different scene each time, so that the result
    cache cannot answer it."""
    with _seed_lock:
        _seed[0] += 1
        seed = _seed[0]
    return scene("whitted.json", 960, 720, samples=8, seed=seed)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default=os.path.join(ROOT, "target/release/raytree"))
    ap.add_argument("--secs", type=float, default=20, help="length of the idle and loaded phases")
    ap.add_argument("--clients", type=int, default=4, help="client threads on /healthz")
    ap.add_argument("--max-requests", type=int, default=2_000_000)
    ap.add_argument("--burst", type=int, default=60, help="submits in the overload burst")
    ap.add_argument("--queue-capacity", type=int, default=8)
    ap.add_argument("--drain-secs", type=float, default=300)
    ap.add_argument("--rss-bound-mb", type=float, default=768)
    args = ap.parse_args()

    port = free_port()
    server = subprocess.Popen(
        [args.bin, "serve", "--addr", f"127.0.0.1:{port}",
         "--queue-capacity", str(args.queue_capacity), "--result-memory-mb", "256"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    tally = Tally()
    rss = {"idle": 0, "peak": 0}
    stop_sampler = threading.Event()

    def sample_rss():
        while not stop_sampler.is_set():
            try:
                with open(f"/proc/{server.pid}/status") as f:
                    for line in f:
                        if line.startswith("VmRSS"):
                            kb = int(line.split()[1])
                            rss["peak"] = max(rss["peak"], kb)
            except OSError:
                return
            time.sleep(0.05)

    try:
        for _ in range(200):
            try:
                c = http.client.HTTPConnection("127.0.0.1", port, timeout=1)
                c.request("GET", "/healthz")
                if c.getresponse().status == 200:
                    break
            except OSError:
                time.sleep(0.05)
        else:
            print("server did not start", file=sys.stderr)
            return 1
        with open(f"/proc/{server.pid}/status") as f:
            rss["idle"] = next(int(line.split()[1]) for line in f if line.startswith("VmRSS"))
        threading.Thread(target=sample_rss, daemon=True).start()

        small = scene("whitted.json", 64, 48)
        accepted = []  # ids of every job the server answered 202 to
        acc_lock = threading.Lock()

        def submit(client, kind, body):
            status, r, data = client.request(kind, "POST", "/v1/renders", body)
            if status == 202:
                with acc_lock:
                    accepted.append(json.loads(data)["id"])
            elif status == 429:
                if r.getheader("Retry-After") is None:
                    tally.fail(f"{kind}: 429 without Retry-After")
            elif status is not None:
                tally.fail(f"{kind}: unexpected HTTP {status}: {data[:200]!r}")
            return status

        def hammer(kind, stop, fn):
            client = Client(port, tally, args.max_requests)
            try:
                while not stop.is_set():
                    fn(client)
            except StopIteration:
                pass

        def health(client):
            status, _, _ = client.request("health", "GET", "/healthz")
            if status not in (200, None):
                tally.fail(f"/healthz answered {status}")

        def run_phase(secs, workers):
            stop = threading.Event()
            threads = [threading.Thread(target=hammer, args=(k, stop, fn)) for k, fn in workers]
            t0 = time.perf_counter()
            for t in threads:
                t.start()
            time.sleep(secs)
            stop.set()
            for t in threads:
                t.join()
            return time.perf_counter() - t0

        results = []

        # idle
        tally.latencies.clear()
        n0 = tally.requests
        took = run_phase(args.secs, [("health", health)] * args.clients)
        h = list(tally.latencies.get("health", []))
        results.append(("idle", "/healthz", (tally.requests - n0) / took, pct(h, 50), pct(h, 99)))

        # a finished small job to trace
        c = Client(port, tally, args.max_requests)
        status, r, _ = c.request("setup", "POST", "/v1/renders?wait=true", small)
        small_id = r.getheader("X-Raytree-Job") if status == 200 else None
        if small_id is None:
            tally.fail(f"the small render answered {status} without its job id")

        # loaded
        tally.latencies.clear()

        def keep_busy(client):
            with acc_lock:
                ids = list(accepted)
            queued = 0
            for i in ids[-args.queue_capacity:]:
                status, _, data = client.request("poll", "GET", f"/v1/renders/{i}")
                if status == 200 and json.loads(data)["status"] in ("queued", "running"):
                    queued += 1
            if queued < 3:
                submit(client, "submit", heavy_scene())
            time.sleep(0.2)

        px = [0]

        def trace_job(client):
            if small_id is None:
                time.sleep(0.1)
                return
            px[0] = (px[0] + 7) % (64 * 48)
            x, y = px[0] % 64, px[0] // 64
            status, _, _ = client.request("trace", "GET", f"/v1/renders/{small_id}/trace?x={x}&y={y}")
            if status not in (200, None):
                tally.fail(f"trace answered {status}")

        trace_body = json.dumps({"scene": json.loads(small), "pixel": [32, 20]}).encode()

        def trace_post(client):
            status, _, _ = client.request("trace-post", "POST", "/v1/trace", trace_body)
            if status not in (200, None):
                tally.fail(f"POST /v1/trace answered {status}")

        n0 = tally.requests
        took = run_phase(args.secs, [("submit", keep_busy), ("trace", trace_job),
                                     ("trace-post", trace_post)] + [("health", health)] * args.clients)
        for kind, label in (("health", "/healthz"), ("trace", "GET …/trace (finished job)"),
                            ("trace-post", "POST /v1/trace")):
            lat = tally.latencies.get(kind, [])
            results.append(("loaded", label, len(lat) / took, pct(lat, 50), pct(lat, 99)))

        # overload: everything at once, far past the queue's capacity
        burst_status = {}
        lock = threading.Lock()

        def burst_one():
            st = submit(Client(port, tally, args.max_requests), "burst", heavy_scene())
            with lock:
                burst_status[st] = burst_status.get(st, 0) + 1

        threads = [threading.Thread(target=burst_one) for _ in range(args.burst)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        with acc_lock:
            ids = list(accepted)

        # drain
        t0 = time.perf_counter()
        ended = {}
        pending = set(ids)
        while pending and time.perf_counter() - t0 < args.drain_secs:
            for i in list(pending):
                status, _, data = c.request("poll", "GET", f"/v1/renders/{i}")
                if status == 200:
                    st = json.loads(data)["status"]
                    if st in ("done", "failed", "cancelled"):
                        ended[st] = ended.get(st, 0) + 1
                        pending.discard(i)
                elif status is not None:
                    tally.fail(f"accepted job {i} answered {status}")
                    pending.discard(i)
            time.sleep(0.2)
        drain = time.perf_counter() - t0
        if pending:
            tally.fail(f"{len(pending)} accepted jobs did not end in {args.drain_secs} s")

        stop_sampler.set()
        peak_mb = rss["peak"] / 1024
        if peak_mb > args.rss_bound_mb:
            tally.fail(f"resident memory peaked at {peak_mb:.0f} MB > {args.rss_bound_mb} MB")
        if server.poll() is not None:
            tally.fail(f"the server exited ({server.returncode})")

        print("| phase | request | req/s | p50 | p99 |")
        print("| --- | --- | --- | --- | --- |")
        for phase, what, rate, p50, p99 in results:
            print(f"| {phase} | {what} | {rate:.0f} | {p50 * 1e3:.2f} ms | {p99 * 1e3:.2f} ms |")
        print()
        print(f"overload burst of {args.burst} submits (queue capacity {args.queue_capacity}): "
              + ", ".join(f"{n} × {s}" for s, n in sorted(burst_status.items(), key=str)))
        print(f"accepted jobs: {len(ids)}, ended in {drain:.1f} s after the burst: "
              + ", ".join(f"{n} {s}" for s, n in sorted(ended.items())))
        statuses = {}
        for per in tally.statuses.values():
            for s, n in per.items():
                statuses[s] = statuses.get(s, 0) + n
        print(f"requests: {tally.requests}; statuses: "
              + ", ".join(f"{n} × {s}" for s, n in sorted(statuses.items())))
        print(f"resident memory: idle {rss['idle'] / 1024:.0f} MB, peak {peak_mb:.0f} MB "
              f"(bound {args.rss_bound_mb:.0f} MB)")
        if tally.errors:
            print(f"\nINVARIANTS BROKEN ({len(tally.errors)}):")
            for e in tally.errors[:20]:
                print("  " + e)
            return 1
        print("invariants held: no 5xx, no dropped connection, every accepted job ended, "
              "memory under its bound")
        return 0
    finally:
        stop_sampler.set()
        server.terminate()
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()


if __name__ == "__main__":
    sys.exit(main())
