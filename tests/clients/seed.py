#!/usr/bin/env python3
"""Seeds a live server with a robot that has data, and writes a schemathesis config that
points generated path, query and body values at it.

Usage: seed.py BASE_URL CONFIG_OUT [--token TOKEN]

Random names almost always get 404 (no such robot) or 422 (no such primitive), so without
this schemathesis never reaches the code behind them: recordings, coverage, predictions,
plots, jobs, trials and evaluations of an existing robot. The seed is one robot `fz`
(nao-h25, 100 Hz) with four primitives with keyframes and labels a, a, b, c, every
recording they need (CSV uploads), an uploaded trial, an evaluation and a sequence job,
plus a second robot `fz-other` (model `other`, which cannot be simulated). The config
binds `robot`, `primitive`, `id`, `sequence` and the primitive names in bodies to
dictionaries of these values with a probability below 1, so random values are still tried.

Only the standard library and httpx (a dependency of both tools) are used.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

import httpx

ROBOT = "fz"
OTHER = "fz-other"
PRIMS = {"A1": "a", "A2": "a", "B1": "b", "C1": "c"}
KEYFRAMES = [
    {"duration_s": 0.3, "joints": {"HeadPitch": 0.2, "RShoulderPitch": 0.5}},
    {"duration_s": 0.3, "joints": {"HeadPitch": 0.0, "RShoulderPitch": 1.2}},
]


def csv_trace(n: int, lean: float) -> bytes:
    rows = ["t,angle_x,angle_y"]
    rows += ["%.2f,%.6f,%.6f" % (i / 100, 0.01 * math.sin(i / 15), lean * (i / n) ** 3) for i in range(n)]
    return ("\n".join(rows) + "\n").encode()


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("base_url")
    ap.add_argument("config_out")
    ap.add_argument("--token")
    args = ap.parse_args()
    headers = {"Authorization": f"Bearer {args.token}"} if args.token else {}
    c = httpx.Client(base_url=args.base_url, headers=headers, timeout=60)

    def ok(resp: httpx.Response, status: int) -> dict:
        if resp.status_code != status:
            sys.exit(f"seed: {resp.request.method} {resp.request.url} gave {resp.status_code}: {resp.text[:300]}")
        return resp.json() if resp.content else {}

    ok(c.post("/v1/robots", json={"name": ROBOT, "model": "nao-h25", "sample_rate_hz": 100}), 201)
    ok(c.post("/v1/robots", json={"name": OTHER, "model": "other", "sample_rate_hz": 50}), 201)
    for p, label in PRIMS.items():
        ok(c.post(f"/v1/robots/{ROBOT}/primitives", json={"name": p, "labels": [label], "keyframes": KEYFRAMES}), 201)
    ok(c.post(f"/v1/robots/{OTHER}/primitives", json={"name": "A1", "labels": ["a"]}), 201)

    recording_ids = []
    csv = {"Content-Type": "text/csv"}
    for p in PRIMS:
        for kind in ("single", "start_single"):
            r = ok(c.post(f"/v1/robots/{ROBOT}/recordings", params={"kind": kind, "primitive": p},
                          content=csv_trace(50, 0.1), headers=csv), 201)
            recording_ids.append(r["id"])
    for a in PRIMS:
        for b in PRIMS:
            if a != b:
                r = ok(c.post(f"/v1/robots/{ROBOT}/recordings", params={"kind": "interpolation", "from": a, "to": b},
                              content=csv_trace(20, 0.9 if (a, b) == ("B1", "C1") else 0.05), headers=csv), 201)
                recording_ids.append(r["id"])

    fell = {"sequence": ["A1", "B1", "C1"], "fell": True, "fall_time_s": 0.5, "angle_x": [0, 0], "angle_y": [0, 1.1]}
    trial = ok(c.post(f"/v1/robots/{ROBOT}/trials", json=fell), 201)
    ok(c.post(f"/v1/robots/{ROBOT}/trials", json={"sequence": ["C1", "A1"], "fell": False}), 201)
    evaluation = ok(c.post(f"/v1/robots/{ROBOT}/evaluations", json={}), 201)
    jobs = ok(c.post(f"/v1/robots/{ROBOT}/simulations", json={"kind": "sequence", "sequence": ["A1", "B1"]}), 202)
    job_id = jobs["jobs"][0]["id"]

    ids = sorted({recording_ids[0], recording_ids[-1], trial["id"], evaluation["id"], job_id})
    config = f"""\
# Written by tests/clients/seed.py for one schemathesis run against a seeded server.
[dictionaries.robots]
values = {json.dumps([ROBOT, OTHER])}

[dictionaries.primitives]
values = {json.dumps(list(PRIMS))}

[dictionaries.labels]
values = {json.dumps(sorted(set(PRIMS.values())))}

[dictionaries.ids]
values = {json.dumps(ids)}

[dictionaries.sequences]
values = ["A1,B1,C1", "C1,A1", "A1,B1,C1,A2"]

[parameters]
"path.robot" = {{ dictionary = "robots", probability = 0.85 }}
"path.primitive" = {{ dictionary = "primitives", probability = 0.7 }}
"path.id" = {{ dictionary = "ids", probability = 0.6 }}
"query.sequence" = {{ dictionary = "sequences", probability = 0.7 }}
"query.primitive" = {{ dictionary = "primitives", probability = 0.6 }}
"query.from" = {{ dictionary = "primitives", probability = 0.6 }}
"query.to" = {{ dictionary = "primitives", probability = 0.6 }}
"body.primitive" = {{ dictionary = "primitives", probability = 0.7 }}
"body.from" = {{ dictionary = "primitives", probability = 0.7 }}
"body.to" = {{ dictionary = "primitives", probability = 0.7 }}
"body.sequence[*]" = {{ dictionary = "primitives", probability = 0.8 }}
"body.sequences[*].[*]" = {{ dictionary = "primitives", probability = 0.8 }}
"body.generate.labels[*]" = {{ dictionary = "labels", probability = 0.8 }}
"""
    with open(args.config_out, "w") as f:
        f.write(config)
    print(f"seeded robot {ROBOT}: {len(PRIMS)} primitives, {len(recording_ids)} recordings, "
          f"trial {trial['id']}, evaluation {evaluation['id']}, job {job_id}; ids {ids}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
