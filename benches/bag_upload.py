#!/usr/bin/env python3
"""How long a ROS 2 bag upload takes: read, decoded, resampled and stored.

Usage: benches/bag_upload.py BASE_URL [MESSAGES ...]

BASE_URL is a running server (http://127.0.0.1:8080), started with a body limit that holds a
trial of the largest size as JSON, for example
  target/release/profeasm serve --db /tmp/bag-bench.db --max-body-bytes 100000000
For each size (default 100000 and 1000000 messages at 100 Hz), the script reports a trial with
that many samples, downloads it as a bag (GET .../trials/{id}.mcap, zstd chunks), then uploads
the bag as a recording five times and prints the bag's size and the upload times (client
wall time, request sent to answer read). Standard library only.
"""

import json
import math
import sys
import time
import urllib.request

base = sys.argv[1].rstrip("/") + "/v1"
sizes = [int(n) for n in sys.argv[2:]] or [100_000, 1_000_000]
robot = f"bag-bench-{int(time.time())}"


def call(method, path, body=None, content_type="application/json"):
    request = urllib.request.Request(base + path, data=body, method=method)
    if body is not None:
        request.add_header("Content-Type", content_type)
    with urllib.request.urlopen(request, timeout=600) as answer:
        return answer.read()


call("POST", "/robots", json.dumps({"name": robot, "model": "nao-h25", "sample_rate_hz": 100}).encode())
call("POST", f"/robots/{robot}/primitives", json.dumps({"name": "A"}).encode())
for n in sizes:
    angle_x = [0.1 * math.sin(k / 70) for k in range(n)]
    angle_y = [0.2 * math.cos(k / 110) for k in range(n)]
    trial = json.loads(call("POST", f"/robots/{robot}/trials", json.dumps(
        {"sequence": ["A"], "fell": False, "angle_x": angle_x, "angle_y": angle_y}).encode()))
    bag = call("GET", f"/robots/{robot}/trials/{trial['id']}.mcap")
    times = []
    for _ in range(5):
        started = time.perf_counter()
        stored = json.loads(call("POST", f"/robots/{robot}/recordings?kind=single&primitive=A",
                                 bag, "application/x-mcap"))
        times.append(time.perf_counter() - started)
        assert stored["samples"] == n, stored
    times.sort()
    print(f"{n} messages, bag {len(bag) / 1e6:.1f} MB: upload min {times[0]:.3f} s, "
          f"median {times[2]:.3f} s, max {times[-1]:.3f} s")
call("DELETE", f"/robots/{robot}")
