#!/usr/bin/env python3
"""How fast the simulated NAO runs: simulated seconds per wall second, as /metrics reports it.

Usage: benches/real_time_factor.py BASE_URL [ITERATIONS]

BASE_URL is a running server with no token (http://127.0.0.1:8080), for example
  target/release/profeasm serve --db /tmp/rtf-bench.db --simulation-workers 1
The script registers a robot with two 0.3 s arm raises, queues `fill: missing` with
ITERATIONS (default 10) iterations of each of the six recordings they need, waits for the
jobs (long-polling GET /v1/jobs/{id}?wait=), and prints the mean real-time factor of those
iterations: the change in profeasm_simulation_real_time_factor_sum over the change in its
_count, read from GET /metrics before and after. Standard library only.
"""

import json
import sys
import time
import urllib.request

base = sys.argv[1].rstrip("/")
iterations = int(sys.argv[2]) if len(sys.argv) > 2 else 10
robot = f"rtf-bench-{int(time.time())}"


def call(method, path, body=None):
    data = None if body is None else json.dumps(body).encode()
    request = urllib.request.Request(base + path, data=data, method=method)
    if data is not None:
        request.add_header("Content-Type", "application/json")
    with urllib.request.urlopen(request, timeout=120) as answer:
        return answer.read().decode()


def real_time_factor_totals():
    """(sum, count) of the real-time factor histogram."""
    totals = {}
    for line in call("GET", "/metrics").splitlines():
        name, _, value = line.partition(" ")
        if name in ("profeasm_simulation_real_time_factor_sum", "profeasm_simulation_real_time_factor_count"):
            totals[name.rsplit("_", 1)[1]] = float(value)
    return totals.get("sum", 0.0), totals.get("count", 0.0)


call("POST", "/v1/robots", {"name": robot, "model": "nao-h25", "sample_rate_hz": 100})
for name, joints in {"RaiseLeft": {"LShoulderPitch": 0.9, "LShoulderRoll": 0.4},
                     "RaiseRight": {"RShoulderPitch": 0.9, "HeadYaw": 0.3}}.items():
    call("POST", f"/v1/robots/{robot}/primitives",
         {"name": name, "labels": [], "keyframes": [{"duration_s": 0.3, "joints": joints}]})
before = real_time_factor_totals()
started = time.monotonic()
jobs = json.loads(call("POST", f"/v1/robots/{robot}/simulations",
                       {"fill": "missing", "iterations": iterations, "seed": 1}))["jobs"]
for job in jobs:
    while json.loads(call("GET", f"/v1/jobs/{job['id']}?wait=30"))["status"] in ("queued", "running"):
        pass
wall = time.monotonic() - started
after = real_time_factor_totals()
count = after[1] - before[1]
print(f"{len(jobs)} jobs, {count:.0f} iterations in {wall:.1f} s: "
      f"mean real-time factor {(after[0] - before[0]) / count:.1f}")
call("DELETE", f"/v1/robots/{robot}")
