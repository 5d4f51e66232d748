#!/usr/bin/env python3
"""The walk-throughs of README.md, docs/simulation.md and docs/formats.md, driven through a client generated from openapi.yaml.

Usage: walkthrough.py BASE_URL [--token TOKEN] [--suffix S] [--sim-timeout SECONDS]

BASE_URL is the server's root (http://127.0.0.1:8080, without /v1). The generated package
`profeasm_client` must be importable: `pip install ./clients/python`, as run.sh does (the
committed generated client, see clients/python/README.md).

Every step goes through the generated, typed `sync_detailed` functions and checks the status
code, the content type and the parsed model. Where the generated client cannot do something,
the step says so and uses the client's own httpx client (`client.get_httpx_client()`, which
carries the base URL and the token) instead:
  * non-JSON request bodies: the generator drops them (it only emits the application/json
    variant, and binary ones, which clients/python/openapi-python-client.yaml maps
    application/x-mcap to),
    so `text/csv` recordings (upload_csv()) and primitives from Webots and Choregraphe files
    (import_primitive()) are posted with the httpx client. ROS 2 bags go through the
    generated client as a File.
  * application/yaml and image/svg+xml responses are not parsed: the steps check the bytes.

Steps run in order, each a function registered with @step; a failing step stops the run
(later steps build on earlier ones). The steps follow those three walk-throughs
(curl, simulation, NAO files), with 5b (`fields`) and 5c (repairs) after the curl one's
step 5; new ones are added as more @step functions, with `ctx.raw`
(the httpx client) for non-JSON bodies. Fixtures are read from tests/fixtures.

The last line is "N passed, N failed"; the exit code is 0 only when every step passed.
"""

from __future__ import annotations

import argparse
import io
import math
import random
import secrets
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, TypeVar, cast, overload
from urllib.parse import quote

try:
    import httpx

    from profeasm_client import AuthenticatedClient, Client
    from profeasm_client.api.evaluations import (
        create_evaluation,
        get_evaluation,
        list_evaluations,
        plot_evaluation,
    )
    from profeasm_client.api.jobs import cancel_job, get_job, list_jobs
    from profeasm_client.api.meta import get_health, get_metrics, get_open_api
    from profeasm_client.api.predictions import plot_prediction, predict_falls, repair_sequence
    from profeasm_client.api.primitives import (
        create_primitive,
        export_primitive_motion,
        delete_primitive,
        get_primitive,
        list_primitives,
    )
    from profeasm_client.api.recordings import (
        delete_recording,
        get_coverage,
        get_recording,
        list_recordings,
        upload_recording,
    )
    from profeasm_client.api.robots import create_robot, delete_robot, get_robot, list_robots
    from profeasm_client.api.simulations import queue_simulations
    from profeasm_client.api.trials import create_trial, export_trial_bag, get_trial, list_trials
    from profeasm_client.models import (
        Coverage,
        Evaluation,
        EvaluationPage,
        EvaluationParams,
        EvaluationRequest,
        Generate,
        GenerateOrder,
        Health,
        Job,
        JobKind,
        JobPage,
        JobStatus,
        Keyframe,
        KeyframeJoints,
        Model,
        NewPrimitive,
        NewRobot,
        NewTrial,
        PredictionParams,
        PredictionRequest,
        PredictionResponse,
        Primitive,
        PrimitivePage,
        Problem,
        QueuedJobs,
        Recording,
        RecordingKeyType1,
        RecordingKind,
        RecordingPage,
        RecordingSummary,
        RecordingUpload,
        RepairRequest,
        RepairRequestOrder,
        RepairResponse,
        ResultField,
        Robot,
        RobotPage,
        SimulationRequest,
        Source,
        Trial,
        TrialPage,
        TrialWithAngles,
    )
    from profeasm_client.types import File, Response, Unset
    from mcap_ros2.reader import read_ros2_messages
    from mcap_ros2.writer import Writer as Ros2BagWriter
except ImportError as e:  # pragma: no cover - environment problem, not a test failure
    print(f"walkthrough: cannot import the generated client: {e}", file=sys.stderr)
    print("walkthrough: install it with pip install ./clients/python", file=sys.stderr)
    sys.exit(2)


PROBLEM_JSON = "application/problem+json"
FIXTURES = Path(__file__).resolve().parent.parent / "fixtures"
CHARADES = ["Angry1", "Angry2", "Sad1", "Sad2", "Surprised1", "Surprised2"]


class Failed(Exception):
    """A check failed; the message says what was expected and what came."""


@dataclass
class Ctx:
    client: AuthenticatedClient  # a plain Client without a token, see main()
    raw: httpx.Client  # the generated client's own httpx client, for non-JSON bodies
    suffix: str
    sim_timeout: float
    state: dict[str, Any] = field(default_factory=dict)

    @property
    def sim_nao(self) -> str:  # the README's "sim-nao"
        return f"sim-nao-{self.suffix}"

    @property
    def nao(self) -> str:  # the simulation walk-through's "nao"
        return f"nao-{self.suffix}"


# ---------------------------------------------------------------------------- checks


def check(cond: bool, what: str) -> None:
    if not cond:
        raise Failed(what)


def describe(resp: Response[Any] | httpx.Response) -> str:
    body = resp.content[:300].decode("utf-8", "replace")
    return f"{resp.status_code} {resp.headers.get('content-type')!r}: {body}"


T = TypeVar("T")


@overload
def expect(resp: Response[Any], status: int, model: type[T], content_type: str | None = ...) -> T: ...
@overload
def expect(resp: Response[Any], status: int, model: None = None, content_type: str | None = ...) -> None: ...
def expect(resp: Response[Any], status: int, model: type[T] | None = None,
           content_type: str | None = "application/json") -> T | None:
    """The response has `status`, `content_type` and parsed into `model`; returns the model."""
    check(resp.status_code == status, f"expected {status}, got {describe(resp)}")
    if content_type is not None:
        got = resp.headers.get("content-type", "")
        check(got.split(";")[0].strip() == content_type,
              f"expected content-type {content_type}, got {got!r}")
    if model is not None:
        check(isinstance(resp.parsed, model),
              f"expected a parsed {model}, got {type(resp.parsed).__name__}: {describe(resp)}")
        return cast(T, resp.parsed)
    return None


def known(value: T | Unset, what: str) -> T:
    """A key a result must carry. The generated PredictionResult has no required key (a
    request's `fields` may leave any out), but one asked for without `fields` has them all."""
    if isinstance(value, Unset):
        raise Failed(f"{what} missing from a result")
    return value


def expect_problem(resp: Response[Any], status: int, slug: str) -> Problem:
    """An RFC 9457 problem of `status` and type urn:profeasm:problem:`slug`."""
    problem = expect(resp, status, Problem, PROBLEM_JSON)
    check(problem.status == status, f"problem.status {problem.status} != {status}")
    check(problem.type_ == f"urn:profeasm:problem:{slug}",
          f"problem.type {problem.type_!r}, expected urn:profeasm:problem:{slug}")
    check(bool(problem.detail), "problem without detail")
    return problem


def expect_raw(resp: httpx.Response, status: int, content_type: str = "application/json") -> httpx.Response:
    check(resp.status_code == status, f"expected {status}, got {describe(resp)}")
    got = resp.headers.get("content-type", "")
    check(got.split(";")[0].strip() == content_type, f"expected content-type {content_type}, got {got!r}")
    return resp


# ----------------------------------------------------------------------------- steps

STEPS: list[tuple[str, Callable[[Ctx], str | None]]] = []


def step(name: str) -> Callable[[Callable[[Ctx], str | None]], Callable[[Ctx], str | None]]:
    def register(fn: Callable[[Ctx], str | None]) -> Callable[[Ctx], str | None]:
        STEPS.append((name, fn))
        return fn
    return register


def trace(n: int, lean: float) -> str:
    """The README's awk trace: n samples at 100 Hz whose angle Y leans by `lean`, faster at the end."""
    rows = ["t,angle_x,angle_y"]
    for i in range(n):
        rows.append("%.2f,%.6f,%.6f" % (i / 100, 0.01 * math.sin(i / 15), lean * (i / n) ** 3))
    return "\n".join(rows) + "\n"


def upload_csv(ctx: Ctx, robot: str, csv: str, **query: str) -> RecordingSummary:
    """POST a text/csv recording. The generated upload_recording only sends JSON bodies, so this
    goes through the generated client's httpx client and parses the answer with the generated
    models."""
    resp = ctx.raw.post(f"/v1/robots/{quote(robot, safe='')}/recordings", params=query,
                        content=csv.encode(), headers={"Content-Type": "text/csv"})
    expect_raw(resp, 201)
    return RecordingSummary.from_dict(resp.json())


def wait_for_jobs(ctx: Ctx, robot: str) -> list[Job]:
    """Waits until no job of `robot` is queued or running: getJob with `wait` answers each time
    a job changes, so this asks again only when something happened (no polling)."""
    deadline = time.monotonic() + ctx.sim_timeout
    while True:
        page = expect(list_jobs.sync_detailed(robot, client=ctx.client, limit=1000), 200, JobPage)
        open_jobs = [j for j in page.items if j.status in (JobStatus.QUEUED, JobStatus.RUNNING)]
        if not open_jobs:
            return page.items
        if time.monotonic() > deadline:
            raise Failed(f"jobs of {robot} still not done after {ctx.sim_timeout:.0f} s: "
                         + ", ".join(f"{j.id}:{j.status}" for j in open_jobs))
        expect(get_job.sync_detailed(open_jobs[0].id, client=ctx.client, wait=30), 200, Job)


@step("health and contract")
def s_health(ctx: Ctx) -> str:
    health = expect(get_health.sync_detailed(client=ctx.client), 200, Health)
    check(health.status == "ok", f"health {health.status!r}")
    # getOpenApi answers application/yaml, which the generator does not parse (parsed is None).
    resp = get_open_api.sync_detailed(client=ctx.client)
    expect(resp, 200, None, "application/yaml")
    check(resp.content.startswith(b"openapi: 3.1"), "the contract does not start with 'openapi: 3.1'")
    return f"{len(resp.content)} bytes of contract"


@step("1. robot sim-nao")
def s_robot(ctx: Ctx) -> str:
    resp = create_robot.sync_detailed(client=ctx.client, body=NewRobot(
        name=ctx.sim_nao, model=Model.NAO_H25, sample_rate_hz=100))
    robot = expect(resp, 201, Robot)
    check(robot.name == ctx.sim_nao and robot.model == Model.NAO_H25 and robot.sample_rate_hz == 100,
          f"robot {robot.to_dict()}")
    check(resp.headers.get("location") == f"/v1/robots/{ctx.sim_nao}",
          f"Location {resp.headers.get('location')!r}")
    check(robot.velocity_fraction == 0.7, f"default velocity_fraction {robot.velocity_fraction}")
    again = expect(get_robot.sync_detailed(ctx.sim_nao, client=ctx.client), 200, Robot)
    check(again.to_dict() == robot.to_dict(), f"GET gives {again.to_dict()} after POST gave {robot.to_dict()}")
    expect_problem(create_robot.sync_detailed(client=ctx.client, body=NewRobot(
        name=ctx.sim_nao, model=Model.NAO_H25, sample_rate_hz=100)), 409, "conflict")
    page = expect(list_robots.sync_detailed(client=ctx.client, limit=1000), 200, RobotPage)
    check(ctx.sim_nao in [r.name for r in page.items], "the new robot is not listed")
    return f"{robot.name}, {robot.model}, {robot.sample_rate_hz} Hz"


@step("1. six charades primitives")
def s_primitives(ctx: Ctx) -> str:
    for p in CHARADES:
        label = p.rstrip("0123456789").lower()
        prim = expect(create_primitive.sync_detailed(ctx.sim_nao, client=ctx.client,
                                                     body=NewPrimitive(name=p, labels=[label])), 201, Primitive)
        check(prim.name == p and prim.labels == [label], f"primitive {prim.to_dict()}")
    page = expect(list_primitives.sync_detailed(ctx.sim_nao, client=ctx.client), 200, PrimitivePage)
    check([x.name for x in page.items] == CHARADES, f"primitives listed {[x.name for x in page.items]}")
    check(page.next_cursor is None, "a next_cursor after the whole list")
    one = expect(get_primitive.sync_detailed(ctx.sim_nao, "Sad2", client=ctx.client), 200, Primitive)
    check(one.labels == ["sad"], f"Sad2 labels {one.labels}")
    return ", ".join(x.name for x in page.items)


@step("2. CSV recordings (httpx: the client has no text/csv body)")
def s_recordings(ctx: Ctx) -> str:
    n = 0
    for p in CHARADES:
        for kind in ("single", "start_single"):
            rec = upload_csv(ctx, ctx.sim_nao, trace(200, 0.08), kind=kind, primitive=p)
            check(rec.kind == kind and rec.primitive == p, f"summary {rec.to_dict()}")
            check(rec.iteration == 1 and rec.samples == 200, f"summary {rec.to_dict()}")
            n += 1
    for a in CHARADES:
        for b in CHARADES:
            if a[:-1] == b[:-1]:
                continue  # same emotion: never adjacent
            hard = a == "Sad2" and b.startswith("Angry") or (a, b) == ("Surprised1", "Sad2")
            csv = trace(15, 0.5) if hard else trace(60, 0.05)
            rec = upload_csv(ctx, ctx.sim_nao, csv, kind="interpolation", **{"from": a, "to": b})
            check(rec.from_ == a and rec.to == b, f"summary {rec.to_dict()}")
            n += 1
    ctx.state["recordings"] = n
    return f"{n} recordings uploaded"


@step("2b. a JSON recording, read back and deleted")
def s_json_recording(ctx: Ctx) -> str:
    body = RecordingUpload(kind=RecordingKind.SINGLE, primitive="Angry1",
                           angle_x=[0.0, 0.01, 0.02], angle_y=[0.0, 0.02, 0.04])
    resp = upload_recording.sync_detailed(ctx.sim_nao, client=ctx.client, body=body)
    rec = expect(resp, 201, RecordingSummary)
    check(rec.iteration == 2 and rec.samples == 3 and rec.source == Source.UPLOADED, f"summary {rec.to_dict()}")
    rid = rec.id
    check(resp.headers.get("location") == f"/v1/robots/{ctx.sim_nao}/recordings/{rid}",
          f"Location {resp.headers.get('location')!r}")
    full = expect(get_recording.sync_detailed(ctx.sim_nao, rid, client=ctx.client), 200, Recording)
    check(full.angle_y == [0.0, 0.02, 0.04], f"angle_y {full.angle_y}")
    expect(delete_recording.sync_detailed(ctx.sim_nao, rid, client=ctx.client), 204, None, None)
    expect_problem(get_recording.sync_detailed(ctx.sim_nao, rid, client=ctx.client), 404, "not-found")
    return f"recording {rid} stored, read and deleted"


@step("2c. recordings listed page by page")
def s_list_recordings(ctx: Ctx) -> str:
    seen: list[Any] = []
    cursor: str | None = None
    pages = 0
    while True:
        kwargs: dict[str, Any] = {"limit": 7}
        if cursor is not None:
            kwargs["cursor"] = cursor
        page = expect(list_recordings.sync_detailed(ctx.sim_nao, client=ctx.client, **kwargs), 200, RecordingPage)
        pages += 1
        seen.extend(page.items)
        check(all("angle_x" not in r.to_dict() for r in page.items), "a list item carries samples")
        cursor = page.next_cursor
        if cursor is None:
            break
        check(pages < 100, "paging does not end")
    check(len(seen) == ctx.state["recordings"], f"{len(seen)} recordings listed, {ctx.state['recordings']} uploaded")
    ids = [r.id for r in seen]
    check(ids == sorted(ids) and len(set(ids)) == len(ids), "items not in creation order or repeated")
    singles = expect(list_recordings.sync_detailed(ctx.sim_nao, client=ctx.client, kind=RecordingKind.SINGLE,
                                                   primitive="Sad2"), 200, RecordingPage)
    check(len(singles.items) == 1, f"kind=single&primitive=Sad2 lists {len(singles.items)}")
    expect_problem(list_recordings.sync_detailed(ctx.sim_nao, client=ctx.client, limit=0), 400, "bad-request")
    expect_problem(list_recordings.sync_detailed(ctx.sim_nao, client=ctx.client, cursor="not-a-cursor"),
                   400, "bad-request")
    return f"{len(seen)} recordings in {pages} pages"


@step("3. coverage")
def s_coverage(ctx: Ctx) -> str:
    cov = expect(get_coverage.sync_detailed(ctx.sim_nao, client=ctx.client), 200, Coverage)
    check(not cov.complete, "coverage complete although same-emotion pairs are missing")
    check(all(isinstance(k, RecordingKeyType1) for k in cov.missing), f"missing {[k.to_dict() for k in cov.missing]}")
    missing = sorted((k.from_, k.to) for k in cov.missing if isinstance(k, RecordingKeyType1))
    expected = sorted((a, b) for a in CHARADES for b in CHARADES if a != b and a[:-1] == b[:-1])
    check(missing == expected, f"missing {missing}, expected {expected}")
    check(all(p.single == 1 and p.start_single == 1 for p in cov.primitives), "a primitive without its recordings")
    return f"{len(cov.missing)} same-emotion pairs missing"


@step("4. predict the 48 generated charades sequences")
def s_generate(ctx: Ctx) -> str:
    body = PredictionRequest(generate=Generate(labels=["angry", "sad", "surprised"], order=GenerateOrder.ANY))
    resp = expect(predict_falls.sync_detailed(ctx.sim_nao, client=ctx.client, body=body), 200, PredictionResponse)
    results = resp.results
    check(len(results) == 48, f"{len(results)} sequences, expected 48")
    falls = {tuple(known(r.sequence, "sequence")): r for r in results if known(r.falls, "falls")}
    check(len(falls) == 10, f"{len(falls)} of 48 fall, the README says 10")
    for seq, t in [(("Angry1", "Surprised1", "Sad2"), 4.68), (("Angry2", "Surprised1", "Sad2"), 4.68),
                   (("Sad2", "Angry1", "Surprised1"), 2.1), (("Surprised2", "Sad2", "Angry2"), 4.68)]:
        check(seq in falls, f"{seq} does not fall")
        got = known(falls[seq].first_fall_time_s, "first_fall_time_s")
        check(got is not None and abs(got - t) < 1e-6, f"{seq} falls at {got}, the README says {t}")
    for r in results:
        if not r.falls:
            check(r.first_fall_time_s is None and r.fall_axis is None, f"standing result {r.to_dict()}")
    check(resp.params.inertial_multiplier == 90, f"effective params {resp.params.to_dict()}")
    ctx.state["generated"] = results
    return f"{len(falls)} of {len(results)} sequences fall"


@step("5. one sequence with trajectories")
def s_one_sequence(ctx: Ctx) -> str:
    body = PredictionRequest(sequences=[["Surprised1", "Sad2", "Angry2"]],
                             params=PredictionParams(inertial_multiplier=90), include_trajectories=True)
    resp = expect(predict_falls.sync_detailed(ctx.sim_nao, client=ctx.client, body=body), 200, PredictionResponse)
    check(len(resp.results) == 1, f"{len(resp.results)} results")
    r = resp.results[0]
    check(r.sequence == ["Surprised1", "Sad2", "Angry2"] and r.falls is True, f"result {r.to_dict()}")
    predicted, stitched = known(r.predicted, "predicted"), known(r.stitched, "stitched")
    check(len(predicted) == len(stitched) > 0, "predicted and stitched of different lengths or empty")
    check(str(r.fall_axis) == "y", f"fall_axis {r.fall_axis!r}")
    svg = plot_prediction.sync_detailed(ctx.sim_nao, client=ctx.client, sequence="Surprised1,Sad2,Angry2")
    expect(svg, 200, None, "image/svg+xml")  # not parsed by the generator
    check(b"<svg" in svg.content[:200], "the plot is not an SVG")
    return f"{len(predicted)} samples, falls at {r.first_fall_time_s} s; plot {len(svg.content)} bytes"


@step("5b. the 48 again, with only the fields a planner needs")
def s_fields(ctx: Ctx) -> str:
    body = PredictionRequest(generate=Generate(labels=["angry", "sad", "surprised"], order=GenerateOrder.ANY),
                             fields=[ResultField.FALLS, ResultField.P_FALL])
    resp = expect(predict_falls.sync_detailed(ctx.sim_nao, client=ctx.client, body=body), 200, PredictionResponse)
    full = ctx.state["generated"]
    got = [r.to_dict() for r in resp.results]
    check(got == [{"falls": r.falls, "p_fall": r.p_fall} for r in full],
          f"results {got[:3]}..., expected falls and p_fall alone, as the full prediction gave them")
    # p_fall agrees with the bit: at least 0.001 when it falls, at most 0.999 when not
    p_falls = [known(r.p_fall, "p_fall") for r in resp.results]
    check(all(p >= 0.001 if r.falls else p <= 0.999 for p, r in zip(p_falls, resp.results)),
          f"p_fall against falls {[(r.falls, r.p_fall) for r in resp.results]}")
    return f"{len(got)} results of 2 keys, p_fall {min(p_falls):.3g} to {max(p_falls):.3g}"


@step("5c. repairs of a falling sequence, predicted to stand")
def s_repairs(ctx: Ctx) -> str:
    falling = ["Surprised1", "Sad2", "Angry2"]  # step 5: it falls
    body = RepairRequest(sequence=falling, order=RepairRequestOrder.ANY, k=3)
    resp = expect(repair_sequence.sync_detailed(ctx.sim_nao, client=ctx.client, body=body), 200, RepairResponse)
    check(resp.labels == ["surprised", "sad", "angry"] and resp.candidates == 48 and resp.exhausted,
          f"task {resp.labels}, {resp.candidates} candidates, exhausted {resp.exhausted}")
    check(len(resp.repairs) == 3 and resp.reason is None and resp.missing == [], f"answer {resp.to_dict()}")
    repairs = [r.sequence for r in resp.repairs]
    check(falling not in repairs, f"the sequence itself among its repairs {repairs}")
    p_falls = [r.p_fall for r in resp.repairs]
    check(p_falls == sorted(p_falls), f"repairs not best first: p_fall {p_falls}")
    # a second prediction says each stands, with the probability the repair gave it
    again = expect(predict_falls.sync_detailed(ctx.sim_nao, client=ctx.client, body=PredictionRequest(
        sequences=repairs, fields=[ResultField.FALLS, ResultField.P_FALL])), 200, PredictionResponse)
    predicted = [(r.falls, r.p_fall) for r in again.results]
    check(all(f is False for f, _ in predicted), f"repairs {repairs} predicted to fall: {predicted}")
    check(all(abs(known(p, "p_fall") - q) < 1e-9 for (_, p), q in zip(predicted, p_falls)),
          f"p_fall predicted {[p for _, p in predicted]}, repairs said {p_falls}")
    return "; ".join(f"{', '.join(s)} ({p:.3g})" for s, p in zip(repairs, p_falls))


@step("errors are problem+json")
def s_errors(ctx: Ctx) -> str:
    expect_problem(get_robot.sync_detailed("no-such-robot", client=ctx.client), 404, "not-found")
    expect_problem(get_primitive.sync_detailed(ctx.sim_nao, "NoSuch", client=ctx.client), 404, "not-found")
    expect_problem(get_job.sync_detailed(2**62, client=ctx.client), 404, "not-found")
    # a batch that lacks recordings lists all of them
    p = expect_problem(predict_falls.sync_detailed(ctx.sim_nao, client=ctx.client,
                                                   body=PredictionRequest(sequences=[["Angry1", "Angry2", "Sad1"]])),
                       422, "missing-recordings")
    check(isinstance(p.missing, list) and [k.to_dict() for k in p.missing]
          == [{"kind": "interpolation", "from": "Angry1", "to": "Angry2"}], f"missing {p.missing}")
    # consecutive repeats are invalid input with a pointer
    p = expect_problem(predict_falls.sync_detailed(ctx.sim_nao, client=ctx.client,
                                                   body=PredictionRequest(sequences=[["Sad1", "Sad1"]])), 422, "invalid-input")
    check(isinstance(p.errors, list) and len(p.errors) >= 1 and p.errors[0].pointer.startswith("/sequences/0"),
          f"errors {p.errors}")
    # a CSV whose time column decreases: the empty pointer (the whole body)
    resp = ctx.raw.post(f"/v1/robots/{ctx.sim_nao}/recordings", params={"kind": "single", "primitive": "Sad1"},
                        content=b"t,angle_x,angle_y\n0.01,0,0\n0.00,0,0\n", headers={"Content-Type": "text/csv"})
    expect_raw(resp, 422, PROBLEM_JSON)
    p = Problem.from_dict(resp.json())
    check(p.type_ == "urn:profeasm:problem:invalid-input" and isinstance(p.errors, list)
          and [e.pointer for e in p.errors] == [""], f"CSV problem {resp.json()}")
    # an invalid robot name fails to deserialize: 422 unprocessable-entity
    resp = ctx.raw.post("/v1/robots", json={"name": "not a name", "model": "nao-h25", "sample_rate_hz": 100})
    expect_raw(resp, 422, PROBLEM_JSON)
    check(Problem.from_dict(resp.json()).type_ == "urn:profeasm:problem:unprocessable-entity", f"{resp.json()}")
    return "404, 422 missing-recordings, 422 invalid-input (JSON and CSV), 422 unprocessable-entity"


@step("trials of sim-nao")
def s_trials(ctx: Ctx) -> str:
    resp = create_trial.sync_detailed(ctx.sim_nao, client=ctx.client, body=NewTrial(
        sequence=["Sad2", "Angry1", "Surprised1"], fell=True, fall_time_s=2.0,
        angle_x=[0.0, 0.0, 0.0], angle_y=[0.0, 0.5, 1.2]))
    trial = expect(resp, 201, Trial)  # the stored trial without its angles
    check(trial.source == Source.UPLOADED and trial.fell and trial.samples == 3, f"trial {trial.to_dict()}")
    got = expect(get_trial.sync_detailed(ctx.sim_nao, trial.id, client=ctx.client), 200, TrialWithAngles)
    check(got.angle_y == [0.0, 0.5, 1.2], f"angle_y {got.angle_y}")
    page = expect(list_trials.sync_detailed(ctx.sim_nao, client=ctx.client), 200, TrialPage)
    check([t.id for t in page.items] == [trial.id] and isinstance(page.items[0], Trial), "trials listed")
    return f"trial {trial.id}"


@step("evaluation of sim-nao")
def s_evaluation(ctx: Ctx) -> str:
    body = EvaluationRequest(inertial_multipliers=[0, 90], params=EvaluationParams(fallen_threshold=1.0))
    ev = expect(create_evaluation.sync_detailed(ctx.sim_nao, client=ctx.client, body=body), 201, Evaluation)
    check([p.inertial_multiplier for p in ev.points] == [0, 90], f"points {[p.to_dict() for p in ev.points]}")
    check([t.to_dict() for t in ev.sequences]
          == [{"sequence": ["Sad2", "Angry1", "Surprised1"], "runs": 1, "runs_fell": 1, "fell": True,
               "fall_fraction": 1.0, "knife_edge": False}],
          f"sequences {[t.to_dict() for t in ev.sequences]}")
    check(ev.knife_edge_sequences == [] and ev.holdout is None, "no knife-edge sequence, no held-out part")
    got = expect(get_evaluation.sync_detailed(ctx.sim_nao, ev.id, client=ctx.client), 200, Evaluation)
    check(got.to_dict() == ev.to_dict(), "GET of the evaluation differs from its POST")
    page = expect(list_evaluations.sync_detailed(ctx.sim_nao, client=ctx.client), 200, EvaluationPage)
    check([e.id for e in page.items] == [ev.id], "evaluations listed")
    svg = plot_evaluation.sync_detailed(ctx.sim_nao, ev.id, client=ctx.client)
    expect(svg, 200, None, "image/svg+xml")  # not parsed by the generator
    check(b"<svg" in svg.content[:200], "the evaluation plot is not an SVG")
    return f"evaluation {ev.id}, recommended multiplier {ev.recommended_inertial_multiplier}"


@step("sim: robot nao and primitives Wave, Bow")
def s_sim_robot(ctx: Ctx) -> str:
    expect(create_robot.sync_detailed(client=ctx.client, body=NewRobot(
        name=ctx.nao, model=Model.NAO_H25, sample_rate_hz=100)), 201, Robot)

    def kf(d: float, joints: dict[str, float]) -> Keyframe:
        j = KeyframeJoints()
        j.additional_properties.update(joints)
        return Keyframe(duration_s=d, joints=j)

    wave = NewPrimitive(name="Wave", labels=["happy"], keyframes=[
        kf(0.6, {"RShoulderPitch": -0.8, "RShoulderRoll": -0.3}), kf(0.4, {"RElbowRoll": 1.2}),
        kf(0.4, {"RElbowRoll": 0.4})])
    bow = NewPrimitive(name="Bow", labels=["polite"], keyframes=[
        kf(0.8, {"HeadPitch": 0.4, "LHipPitch": -0.7, "RHipPitch": -0.7}),
        kf(0.8, {"HeadPitch": 0.0, "LHipPitch": -0.45, "RHipPitch": -0.45})])
    for p in (wave, bow):
        got = expect(create_primitive.sync_detailed(ctx.nao, client=ctx.client, body=p), 201, Primitive)
        check(isinstance(got.keyframes, list) and isinstance(p.keyframes, list)
              and len(got.keyframes) == len(p.keyframes), f"{got.to_dict()}")
    # a keyframe beyond the joint's limits is invalid input
    bad = NewPrimitive(name="Bad", labels=["x"], keyframes=[kf(0.5, {"HeadPitch": 3.0})])
    problem = expect_problem(create_primitive.sync_detailed(ctx.nao, client=ctx.client, body=bad), 422, "invalid-input")
    check(isinstance(problem.errors, list) and any("HeadPitch" in e.pointer for e in problem.errors),
          f"errors {problem.errors}")
    return "Wave, Bow"


@step("sim: fill the missing recordings (3 iterations, seed 42)")
def s_sim_fill(ctx: Ctx) -> str:
    t0 = time.monotonic()
    queued = expect(queue_simulations.sync_detailed(ctx.nao, client=ctx.client,
                                                    body=SimulationRequest(fill="missing", iterations=3, seed=42)),
                    202, QueuedJobs)
    check(len(queued.jobs) == 6 and all(j.status == JobStatus.QUEUED for j in queued.jobs),
          f"queued {[(j.kind, j.status) for j in queued.jobs]}")
    jobs = wait_for_jobs(ctx, ctx.nao)
    check(all(j.status == JobStatus.SUCCEEDED and j.completed == 3 for j in jobs),
          f"jobs {[(j.id, j.status, j.completed, j.error) for j in jobs]}")
    one = expect(get_job.sync_detailed(queued.jobs[0].id, client=ctx.client), 200, Job)
    ctx.state["succeeded_job"] = one.id
    check(one.progress == 1.0 and one.finished_at is not None, f"job {one.to_dict()}")
    cov = expect(get_coverage.sync_detailed(ctx.nao, client=ctx.client), 200, Coverage)
    check(cov.complete and cov.missing == [], f"coverage after the fill {cov.to_dict()}")
    recs = expect(list_recordings.sync_detailed(ctx.nao, client=ctx.client), 200, RecordingPage)
    check(len(recs.items) == 18 and all(r.source == Source.SIMULATED and r.seed is not None for r in recs.items),
          f"{len(recs.items)} recordings after the fill")
    # the same request again queues nothing: everything is filled, and the answer says so
    again = expect(queue_simulations.sync_detailed(ctx.nao, client=ctx.client,
                                                   body=SimulationRequest(fill="missing", iterations=3, seed=42)),
                   200, QueuedJobs)
    check(again.jobs == [] and str(again.detail).startswith("nothing to fill"),
          f"a second fill answered {again.to_dict()}")
    return f"{len(jobs)} jobs, 18 recordings in {time.monotonic() - t0:.1f} s"


@step("sim: predict, then a sequence trial")
def s_sim_trial(ctx: Ctx) -> str:
    pred = expect(predict_falls.sync_detailed(ctx.nao, client=ctx.client,
                                              body=PredictionRequest(sequences=[["Wave", "Bow"], ["Bow", "Wave"]])),
                  200, PredictionResponse)
    check([r.sequence for r in pred.results] == [["Wave", "Bow"], ["Bow", "Wave"]], "results out of order")
    body = SimulationRequest(kind=JobKind.SEQUENCE, sequence=["Wave", "Bow"], iterations=2)
    queued = expect(queue_simulations.sync_detailed(ctx.nao, client=ctx.client, body=body), 202, QueuedJobs)
    check(len(queued.jobs) == 1 and queued.jobs[0].primitives == ["Wave", "Bow"], f"queued {queued.to_dict()}")
    jobs = wait_for_jobs(ctx, ctx.nao)
    check(all(j.status == JobStatus.SUCCEEDED for j in jobs), f"jobs {[(j.id, j.status, j.error) for j in jobs]}")
    trials = expect(list_trials.sync_detailed(ctx.nao, client=ctx.client), 200, TrialPage)
    check(len(trials.items) == 2 and all(t.source == Source.SIMULATED and t.job_id == queued.jobs[0].id
                                         and t.sequence == ["Wave", "Bow"] for t in trials.items),
          f"trials {[t.to_dict() for t in trials.items]}")
    falls = [r.falls for r in pred.results]
    fell = [t.fell for t in trials.items]
    return f"predicted falls {falls}; simulated Wave, Bow fell {fell}"


@step("sim: cancel a queued job")
def s_sim_cancel(ctx: Ctx) -> str:
    body = SimulationRequest(kind=JobKind.SEQUENCE, sequence=["Bow", "Wave", "Bow", "Wave"], iterations=100)
    queued = expect(queue_simulations.sync_detailed(ctx.nao, client=ctx.client, body=body), 202, QueuedJobs)
    jid = queued.jobs[0].id
    job = expect(cancel_job.sync_detailed(jid, client=ctx.client), 200, Job)
    check(job.status == JobStatus.CANCELLED, f"status after cancel {job.status}")
    again = expect(cancel_job.sync_detailed(jid, client=ctx.client), 200, Job)  # changes nothing
    check(again.status == JobStatus.CANCELLED, f"status after a second cancel {again.status}")
    # a job that succeeded cannot be cancelled
    expect_problem(cancel_job.sync_detailed(ctx.state["succeeded_job"], client=ctx.client), 409, "conflict")
    jobs = wait_for_jobs(ctx, ctx.nao)
    final = [j for j in jobs if j.id == jid][0]
    check(final.status == JobStatus.CANCELLED and final.completed < 100, f"job {final.to_dict()}")
    return f"job {jid} cancelled after {final.completed} of 100 iterations"


def import_primitive(ctx: Ctx, robot: str, name: str, labels: str, content_type: str, data: bytes) -> Primitive:
    """POST a keyframe file as a primitive. The generated create_primitive only sends JSON
    (the generator drops the text/x-webots-motion, text/x-choregraphe-python and
    application/x-choregraphe-xar bodies), so this goes through the httpx client; the
    answer parses into the generated Primitive (with its ImportReport)."""
    resp = ctx.raw.post(f"/v1/robots/{quote(robot, safe='')}/primitives", params={"name": name, "labels": labels},
                        content=data, headers={"Content-Type": content_type})
    expect_raw(resp, 201)
    return Primitive.from_dict(resp.json())


def naoqi_log(n: int, lean: float, rng: random.Random) -> str:
    """Like the README's naoqi_log: ALMemory polled at about 100 Hz by a laptop and written by
    pandas (an index column, a jittery clock, unused sensors)."""
    rows = [",Time,AccX,AccZ,GyrY,AngX,AngY"]
    t = 0.0
    for i in range(n):
        rows.append("%d,%.4f,0.1,-9.8,0.0,%.5f,%.5f" % (i, t, 0.005 * math.sin(i / 9), lean * (i / n) ** 3))
        t += 0.01 + (rng.random() - 0.5) * 0.004
    return "\n".join(rows) + "\n"


CHOREGRAPHE_NOD = b"""# Choregraphe simplified export in Python.
names = list()
times = list()
keys = list()
names.append("HeadPitch")
times.append([0.4, 0.8, 1.2])
keys.append([0.3, -0.1, 0.6])
"""


@step("files: Webots .motion and Choregraphe imports (httpx: the client sends only JSON)")
def s_files_import(ctx: Ctx) -> str:
    robot = f"my-nao-{ctx.suffix}"
    ctx.state["my_nao"] = robot
    expect(create_robot.sync_detailed(client=ctx.client, body=NewRobot(
        name=robot, model=Model.NAO_H25, sample_rate_hz=100)), 201, Robot)
    motion = (FIXTURES / "webots" / "HandWave.motion").read_bytes()
    wave = import_primitive(ctx, robot, "HandWave", "greet", "text/x-webots-motion", motion)
    check(isinstance(wave.keyframes, list) and len(wave.keyframes) == 37, f"HandWave {wave.to_dict()}")
    check(wave.to_dict().get("import", {}).get("format") == "webots_motion",
          f"HandWave import report {wave.to_dict().get('import')}")
    nod = import_primitive(ctx, robot, "Nod", "agree", "text/x-choregraphe-python", CHOREGRAPHE_NOD)
    report = nod.to_dict().get("import", {})
    check(isinstance(nod.keyframes, list) and len(nod.keyframes) == 3, f"Nod {nod.to_dict()}")
    check([(c["joint"], c["from"], c["to"]) for c in report.get("clamps", [])] == [("HeadPitch", 0.6, 0.514872)],
          f"Nod clamps {report.get('clamps')}")
    # and back to Webots, through the generated client (a text/x-webots-motion answer is a str)
    back = export_primitive_motion.sync_detailed(robot, "HandWave", client=ctx.client)
    text = expect(back, 200, str, "text/x-webots-motion")
    check(text.startswith("#WEBOTS_MOTION,V1.0,"), f"export starts {text[:60]!r}")
    again = import_primitive(ctx, robot, "HandWave2", "greet", "text/x-webots-motion", back.content)
    check([k.to_dict() for k in again.keyframes or []] == [k.to_dict() for k in wave.keyframes or []],
          "the exported .motion does not import to the same keyframes")
    # a file that does not parse is a 422 naming the line
    resp = ctx.raw.post(f"/v1/robots/{robot}/primitives", params={"name": "Broken"},
                        content=b"#WEBOTS_MOTION,V1.0,HeadPitch\n00:00:abc,Pose1,0.1\n",
                        headers={"Content-Type": "text/x-webots-motion"})
    expect_raw(resp, 422, PROBLEM_JSON)
    check("line" in resp.json().get("detail", ""), f"parse error without a line: {resp.json()}")
    return f"HandWave {len(wave.keyframes or [])} keyframes, Nod {len(nod.keyframes or [])} (1 clamp), .motion round trip"


@step("files: NAOqi CSV logs, resampled, then predictions and metrics")
def s_files_logs(ctx: Ctx) -> str:
    robot = ctx.state["my_nao"]
    rng = random.Random(7)
    for query, n, lean in [({"kind": "single", "primitive": "HandWave"}, 500, 0.05),
                           ({"kind": "start_single", "primitive": "HandWave"}, 500, 0.05),
                           ({"kind": "single", "primitive": "Nod"}, 120, 0.1),
                           ({"kind": "start_single", "primitive": "Nod"}, 120, 0.1),
                           ({"kind": "interpolation", "from": "HandWave", "to": "Nod"}, 40, 0.02),
                           ({"kind": "interpolation", "from": "Nod", "to": "HandWave"}, 15, 0.4)]:
        rec = upload_csv(ctx, robot, naoqi_log(n, lean, rng), **query)
        check(rec.sample_rate_hz == 100 and abs(rec.samples - n) <= n * 0.1 + 2,
              f"{query}: {n} rows became {rec.samples} samples")
    body = PredictionRequest(sequences=[["HandWave", "Nod"], ["Nod", "HandWave"]])
    pred = expect(predict_falls.sync_detailed(robot, client=ctx.client, body=body), 200, PredictionResponse)
    falls = [r.falls for r in pred.results]
    check(falls == [False, True], f"falls {falls}, the README says HandWave, Nod stands and Nod, HandWave falls")
    metrics = expect(get_metrics.sync_detailed(client=ctx.client), 200, str, "application/openmetrics-text")
    check("profeasm_predicted_sequences_total" in metrics, "no profeasm_predicted_sequences_total in /metrics")
    expect(delete_robot.sync_detailed(robot, client=ctx.client), 204, None, None)
    return f"6 logs uploaded; falls {falls}; /metrics {len(metrics)} bytes"


# sensor_msgs/msg/Imu as rosbag2 stores its definition: the type, then each type it uses.
IMU_MSGDEF = """std_msgs/Header header
geometry_msgs/Quaternion orientation
float64[9] orientation_covariance
geometry_msgs/Vector3 angular_velocity
float64[9] angular_velocity_covariance
geometry_msgs/Vector3 linear_acceleration
float64[9] linear_acceleration_covariance
================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
================================================================================
MSG: geometry_msgs/Quaternion
float64 x 0
float64 y 0
float64 z 0
float64 w 1
================================================================================
MSG: geometry_msgs/Vector3
float64 x
float64 y
float64 z
"""


def rpy_quaternion(roll: float, pitch: float, yaw: float) -> dict[str, float]:
    """tf2's setRPY, as naoqi_driver turns AngleX, AngleY, AngleZ into the torso's orientation."""
    sr, cr = math.sin(roll / 2), math.cos(roll / 2)
    sp, cp = math.sin(pitch / 2), math.cos(pitch / 2)
    sy, cy = math.sin(yaw / 2), math.cos(yaw / 2)
    return {"x": sr * cp * cy - cr * sp * sy, "y": cr * sp * cy + sr * cp * sy,
            "z": cr * cp * sy - sr * sp * cy, "w": cr * cp * cy + sr * sp * sy}


def roll_pitch(q: Any) -> tuple[float, float]:
    """The Euler roll and pitch of an orientation, by the textbook formulas."""
    roll = math.atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (q.w * q.y - q.z * q.x))))
    return roll, pitch


@step("files: a ROS 2 bag from mcap-ros2-support, and a trial back as a bag")
def s_files_bag(ctx: Ctx) -> str:
    robot = f"bag-nao-{ctx.suffix}"
    expect(create_robot.sync_detailed(client=ctx.client, body=NewRobot(
        name=robot, model=Model.NAO_H25, sample_rate_hz=100)), 201, Robot)
    expect(create_primitive.sync_detailed(robot, client=ctx.client, body=NewPrimitive(name="Lean")), 201, Primitive)
    # The torso's IMU at 100 Hz, received 2 ms after each measurement, turning as it rocks,
    # beside a topic the service skips.
    turns = [(0.15 * math.sin(k / 7), 0.3 * math.cos(k / 11) - 0.1, 0.02 * k) for k in range(80)]
    buf = io.BytesIO()
    writer = Ros2BagWriter(buf)
    imu = writer.register_msgdef("sensor_msgs/msg/Imu", IMU_MSGDEF)
    chatter = writer.register_msgdef("std_msgs/msg/String", "string data\n")
    start_ns = 1_766_300_000 * 10**9
    zero = {"x": 0.0, "y": 0.0, "z": 0.0}
    for k, (roll, pitch, yaw) in enumerate(turns):
        stamp = start_ns + k * 10_000_000
        writer.write_message("/imu/torso", imu, {
            "header": {"stamp": {"sec": stamp // 10**9, "nanosec": stamp % 10**9}, "frame_id": "base_link"},
            "orientation": rpy_quaternion(roll, pitch, yaw), "orientation_covariance": [0.0] * 9,
            "angular_velocity": zero, "angular_velocity_covariance": [0.0] * 9,
            "linear_acceleration": {"x": 0.0, "y": 0.0, "z": 9.81}, "linear_acceleration_covariance": [0.0] * 9,
        }, log_time=stamp + 2_000_000, sequence=k)
        if k % 10 == 0:
            writer.write_message("/chatter", chatter, {"data": "hello"}, log_time=stamp)
    writer.finish()  # type: ignore[no-untyped-call]  # mcap's Writer.finish has no annotations
    buf.seek(0)
    summary = expect(upload_recording.sync_detailed(
        robot, client=ctx.client, body=File(payload=buf, mime_type="application/x-mcap"),
        kind=RecordingKind.SINGLE, primitive="Lean"), 201, RecordingSummary)
    rec = expect(get_recording.sync_detailed(robot, summary.id, client=ctx.client), 200, Recording)
    check(len(rec.angle_x) == len(turns), f"{len(turns)} messages became {len(rec.angle_x)} samples")
    worst = max(max(abs(x - r), abs(y - p)) for x, y, (r, p, _) in zip(rec.angle_x, rec.angle_y, turns))
    check(worst < 1e-9, f"angles differ from the roll and pitch written by up to {worst}")

    # A trial's angles come back as a bag that mcap-ros2-support reads.
    sent_x = [0.01 * math.sin(k / 5) for k in range(30)]
    sent_y = [0.004 * k - 0.05 for k in range(30)]
    trial = expect(create_trial.sync_detailed(robot, client=ctx.client, body=NewTrial(
        sequence=["Lean"], fell=False, angle_x=sent_x, angle_y=sent_y)), 201, Trial)
    bag = expect(export_trial_bag.sync_detailed(robot, trial.id, client=ctx.client), 200, File,
                 "application/x-mcap")
    messages = list(read_ros2_messages(bag.payload))
    check([m.channel.topic for m in messages] == ["/imu/torso"] * 30, "the trial's bag has 30 /imu/torso messages")
    for k, m in enumerate(messages):
        roll, pitch = roll_pitch(m.ros_msg.orientation)
        stamp = m.ros_msg.header.stamp.sec * 10**9 + m.ros_msg.header.stamp.nanosec
        check(abs(roll - sent_x[k]) < 1e-9 and abs(pitch - sent_y[k]) < 1e-9 and stamp == k * 10_000_000,
              f"message {k}: roll {roll}, pitch {pitch}, stamp {stamp}; sent {sent_x[k]}, {sent_y[k]}")
    expect(delete_robot.sync_detailed(robot, client=ctx.client), 204, None, None)
    return f"{len(turns)} IMU messages within {worst:.1e} rad; the trial's bag read back"


@step("clean up: delete a primitive and both robots")
def s_cleanup(ctx: Ctx) -> str:
    expect(delete_primitive.sync_detailed(ctx.sim_nao, "Sad1", client=ctx.client), 204, None, None)
    recs = expect(list_recordings.sync_detailed(ctx.sim_nao, client=ctx.client, primitive="Sad1"), 200, RecordingPage)
    check(recs.items == [], "deleting a primitive left its recordings")
    for name in (ctx.sim_nao, ctx.nao):
        expect(delete_robot.sync_detailed(name, client=ctx.client), 204, None, None)
        expect_problem(get_robot.sync_detailed(name, client=ctx.client), 404, "not-found")
    return "deleted"


# ------------------------------------------------------------------------------ main


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("base_url", help="the server's root, such as http://127.0.0.1:8080")
    ap.add_argument("--token", help="the server's PROFEASM_TOKEN, if it has one")
    ap.add_argument("--suffix", default=secrets.token_hex(3), help="appended to robot names (default: random)")
    ap.add_argument("--sim-timeout", type=float, default=300, help="seconds to wait for simulation jobs")
    args = ap.parse_args()

    timeout = httpx.Timeout(60.0)
    client: AuthenticatedClient
    if args.token:
        client = AuthenticatedClient(base_url=args.base_url, token=args.token, timeout=timeout)
    else:
        # The generated /v1 functions are typed to take an AuthenticatedClient (the generator
        # ignores the `{}` alternative in `security`), but a plain Client works at run time:
        # cast once here rather than ignored at every call.
        client = cast(AuthenticatedClient, Client(base_url=args.base_url, timeout=timeout))
    ctx = Ctx(client=client, raw=client.get_httpx_client(), suffix=args.suffix, sim_timeout=args.sim_timeout)

    if args.token:  # the token is needed: without it, 401 problem
        bare = Client(base_url=args.base_url, timeout=timeout)
        r = list_robots.sync_detailed(client=bare)  # type: ignore[arg-type]
        if r.status_code != 401 or "bearer" not in r.headers.get("www-authenticate", "").lower():
            print(f"FAIL  token required: expected 401 with WWW-Authenticate: Bearer, got {describe(r)}")
            print("0 passed, 1 failed")
            return 1
        print("ok    without the token: 401 with WWW-Authenticate: Bearer", flush=True)

    passed = failed = 0
    for name, fn in STEPS:
        t0 = time.monotonic()
        try:
            note = fn(ctx)
        except Failed as e:
            failed += 1
            print(f"FAIL  {name} ({time.monotonic() - t0:.2f} s): {e}", flush=True)
            break
        except Exception:  # a crash in the client or the script is a failure too
            failed += 1
            print(f"FAIL  {name} ({time.monotonic() - t0:.2f} s): unexpected exception", flush=True)
            traceback.print_exc(file=sys.stdout)
            break
        passed += 1
        print(f"ok    {name} ({time.monotonic() - t0:.2f} s){': ' + note if note else ''}", flush=True)
    skipped = len(STEPS) - passed - failed
    print(f"{passed} passed, {failed} failed" + (f", {skipped} skipped" if skipped else ""))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
