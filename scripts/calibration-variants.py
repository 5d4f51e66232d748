#!/usr/bin/env python3
"""What each idea of the fall probability contributed, held out (docs/calibration.md).

Reads the per-sequence features an `experiment charades` report holds (`risk.sequences`:
lane 0's bit, the ensemble's falling lanes and score, the first unsafe segment) with each
sequence's trials, and scores variants of the calibration leave-one-sequence-out, as the
experiment scores the one the service ships: the Brier score against the fall fractions,
precision / recall of p_fall > 0.5 against the majorities, and how many knife-edge and firm
sequences fall in the unsure band. The last variant is the service's model; the script checks
its Brier score against the report's own.

    python3 scripts/calibration-variants.py docs/charades/report.json
"""

import json
import math
import sys

RIDGE = 0.01  # profeasm_core::risk's
BAND = (0.06, 0.85)  # UNSURE_BAND
DISAGREEMENT = 1 / 3
SEGMENT_PRIOR_RUNS = 10.0
SEGMENT_CURVE_SEQUENCES = 3


def logistic(x):
    return 1 / (1 + math.exp(-x)) if x > -700 else 0.0


def softplus(z):
    return z if z > 30 else math.log1p(math.exp(z))


def fit(points):
    """The monotone logistic curve of (score, runs, fell) points, as `Curve::fit`."""
    if sum(r for _, r, _ in points) == 0:
        return None
    a = b = 0.0

    def loss(a, b):
        return sum(r * softplus(a + b * s) - f * (a + b * s) for s, r, f in points) + RIDGE / 2 * (a * a + b * b)

    for _ in range(100):
        ga, gb, haa, hab, hbb = RIDGE * a, RIDGE * b, RIDGE, 0.0, RIDGE
        for s, r, f in points:
            p = logistic(a + b * s)
            residual, w = r * p - f, r * p * (1 - p)
            ga, gb = ga + residual, gb + residual * s
            haa, hab, hbb = haa + w, hab + w * s, hbb + w * s * s
        det = haa * hbb - hab * hab
        step_a, step_b = (hbb * ga - hab * gb) / det, (haa * gb - hab * ga) / det
        before, scale = loss(a, b), 1.0
        while scale > 1e-6:
            na, nb = a - scale * step_a, b - scale * step_b
            if loss(na, nb) <= before:
                break
            scale /= 2
        moved = abs(na - a) + abs(nb - b)
        a, b = na, nb
        if moved < 1e-10:
            break
    if b < 0:
        runs, fell = sum(r for _, r, _ in points), sum(f for _, _, f in points)
        p = (fell + 0.5) / (runs + 1)
        a, b = math.log(p / (1 - p)), 0.0
    return a, b


def coherent(p, falls):
    return max(p, 0.001) if falls else min(p, 0.999)


def step_of(sequence, segment):
    """The step (from, to, position) the crossing segment belongs to."""
    to = segment.split("-")[1] if "-" in segment else segment
    position = sequence.index(to)
    return (sequence[position - 1], to, position)


def variant(kind):
    def predict(train, q):
        def points(keep):
            return [(t["score"], t["runs"], t["fell"]) for t in train if keep(t)]

        if kind == "Algorithm 1's bit":
            return coherent(1.0 if q["falls"] else 0.0, q["falls"])
        if kind == "ensemble score, uncalibrated":
            return coherent(logistic((q["score"] - 1) / 0.1), q["falls"])
        pooled = fit(points(lambda t: True))
        curve = pooled if kind == "one curve of the score" else fit(points(lambda t: t["falls"] == q["falls"])) or pooled
        p = logistic(curve[0] + curve[1] * q["score"])
        if q["falls"] and kind in VARIANTS[4:]:
            same_segment = lambda t: t["falls"] and t["segment"] == q["segment"]
            if kind == VARIANTS[-1]:
                step = step_of(q["sequence"], q["segment"])
                group = points(lambda t: same_segment(t) or step in t["steps"])
            else:
                group = points(same_segment)
            if kind != "+ the segment's runs pooled" and len(group) >= SEGMENT_CURVE_SEQUENCES:
                a, b = fit(group)
                p = logistic(a + b * q["score"])
            else:
                runs, fell = sum(r for _, r, _ in group), sum(f for _, _, f in group)
                p = (fell + SEGMENT_PRIOR_RUNS * p) / (runs + SEGMENT_PRIOR_RUNS)
        return coherent(p, q["falls"])

    return predict


VARIANTS = [
    "Algorithm 1's bit",
    "ensemble score, uncalibrated",
    "one curve of the score",
    "two curves (lane 0 stands / falls)",
    "+ the segment's runs pooled",
    "+ a curve per segment",
    "+ the sequences through the same step at its position",
]


def rows_of(condition):
    truths = {tuple(t["sequence"]): t for t in condition["sequences"]}
    rows = []
    for r in condition["risk"]["sequences"]:
        t = truths[tuple(r["sequence"])]
        sequence = r["sequence"]
        steps = {(sequence[i - 1], sequence[i], i) for i in range(1, len(sequence))}
        rows.append(dict(sequence=sequence, steps=steps, score=r["score"], falls=r["falls"], lanes=r["lanes"], falling=r["falling_lanes"],
                         segment=r["first_unsafe_segment"], runs=t["runs"], fell=t["runs_fell"],
                         fraction=t["fall_fraction"], knife_edge=t["knife_edge"], majority=t["fell"]))
    return rows


def score(rows, predict):
    ps = [predict(rows[:i] + rows[i + 1:], q) for i, q in enumerate(rows)]
    brier = sum((p - r["fraction"]) ** 2 for p, r in zip(ps, rows)) / len(rows)
    tp = sum(p > 0.5 and r["majority"] for p, r in zip(ps, rows))
    fp = sum(p > 0.5 and not r["majority"] for p, r in zip(ps, rows))
    fn = sum(p <= 0.5 and r["majority"] for p, r in zip(ps, rows))

    def unsure(p, r):
        share = r["falling"] / r["lanes"]
        return BAND[0] <= p <= BAND[1] or DISAGREEMENT <= share <= 1 - DISAGREEMENT

    knife = sum(r["knife_edge"] and unsure(p, r) for p, r in zip(ps, rows))
    firm = sum(not r["knife_edge"] and unsure(p, r) for p, r in zip(ps, rows))
    ratio = lambda a, b: f"{a / b:.2f}" if b else "–"
    return brier, ratio(tp, tp + fp), ratio(tp, tp + fn), knife, sum(r["knife_edge"] for r in rows), firm, sum(not r["knife_edge"] for r in rows)


def main():
    report = json.load(open(sys.argv[1]))
    for condition in report["conditions"]:
        rows = rows_of(condition)
        print(f"{condition['name']}: variant | Brier | p_fall > 0.5 precision / recall | unsure knife-edge | unsure firm")
        for kind in VARIANTS:
            brier, precision, recall, knife, knives, firm, firms = score(rows, variant(kind))
            print(f"  {kind} | {brier:.4f} | {precision} / {recall} | {knife} of {knives} | {firm} of {firms}")
        shipped = score(rows, variant(VARIANTS[-1]))[0]
        reported = condition["risk"]["brier"]
        assert abs(shipped - reported) < 1e-9, f"the last variant ({shipped}) is not the report's model ({reported})"


if __name__ == "__main__":
    main()
