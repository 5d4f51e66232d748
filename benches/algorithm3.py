"""A plain Python transcription of the paper's Algorithms 3-5 (Stitch, Feasibility,
Multiplier), loop by loop: the denominator of the speed ratios in benches/predictions.rs.

Usage: python3 benches/algorithm3.py WORKLOAD.json
The workload holds processed traces ("single", "start_single" by primitive, "interpolation"
by "from,to"), "sequences" (lists of primitive indices) and "params". Prints one JSON line:
how many sequences were predicted, how many fell, and the seconds the predictions took
(loading excluded).
"""

import json
import math
import sys
import time


def multiplier(a, step_multiplier, p):
    if abs(a) < p["acc_threshold"]:
        step_multiplier -= p["step_multiplier_dec"]
    else:
        step_multiplier += a * p["inertial_multiplier"]
    if step_multiplier < 0.0:
        step_multiplier = 0.0
    return step_multiplier


def stitch(single_p1, interpolations, start_singles):
    data = list(single_p1)
    last_angle = single_p1[-1]
    for interp, ss in zip(interpolations, start_singles):
        for i in range(1, len(interp)):
            last_angle += interp[i] - interp[i - 1]
            data.append(last_angle)
        for i in range(1, len(ss)):
            last_angle += ss[i] - ss[i - 1]
            data.append(last_angle)
    return data


def feasibility(single_p1, data, p):
    n = len(data)
    v = [0.0] * (n + 1)
    a = [0.0] * (n + 1)
    for i in range(2, n + 1):
        v[i] = data[i - 1] - data[i - 2]
    for i in range(2, n + 1):
        a[i] = v[i] - v[i - 1]
    predict_traj = list(single_p1)
    step_multiplier = 0.0
    for i in range(1, len(single_p1) + 1):
        step_multiplier = multiplier(a[i], step_multiplier, p)
    has_fallen = False
    for i in range(len(single_p1) + 1, n + 1):
        factor = math.exp(step_multiplier) if v[i] != 0.0 else 0.0
        predict_angle = v[i] * factor + predict_traj[i - 2]
        step_multiplier = multiplier(a[i], step_multiplier, p)
        predict_traj.append(predict_angle)
        if abs(predict_angle) > p["fallen_threshold"]:
            has_fallen = True
    return has_fallen


def main():
    with open(sys.argv[1]) as f:
        workload = json.load(f)
    single = {int(k): v for k, v in workload["single"].items()}
    start = {int(k): v for k, v in workload["start_single"].items()}
    interp = {tuple(map(int, k.split(","))): v for k, v in workload["interpolation"].items()}
    params = workload["params"]
    sequences = workload["sequences"]
    began = time.perf_counter()
    falls = 0
    for s in sequences:
        pairs = list(zip(s, s[1:]))
        data = stitch(single[s[0]], [interp[pq] for pq in pairs], [start[q] for _, q in pairs])
        falls += feasibility(single[s[0]], data, params)
    seconds = time.perf_counter() - began
    print(json.dumps({"sequences": len(sequences), "falls": falls, "seconds": seconds}))


if __name__ == "__main__":
    main()
