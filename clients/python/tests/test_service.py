"""The hand-written half of the package against a live server.

Run with the server's root in PROFEASM_URL (and its token, if any, in PROFEASM_TOKEN):
    PROFEASM_URL=http://127.0.0.1:8080 python -m pytest clients/python/tests
tests/clients/run.sh does, against the server it starts.
"""

from __future__ import annotations

import math
import os
import secrets
from collections.abc import Iterator
from pathlib import Path

import pytest

from profeasm import JobFailed, ProblemError, Service
from profeasm_client.api.robots import create_robot, delete_robot
from profeasm_client.api.simulations import queue_simulations
from profeasm_client.api.trials import create_trial, export_trial_bag
from profeasm_client.models import (
    Job,
    Model,
    NewRobot,
    NewTrial,
    QueuedJobs,
    ResultField,
    SimulationRequest,
    Trial,
)
from profeasm_client.types import UNSET

FIXTURES = Path(__file__).resolve().parents[3] / "tests" / "fixtures" / "webots"


@pytest.fixture(scope="module")
def service() -> Service:
    url = os.environ.get("PROFEASM_URL")
    if not url:
        pytest.skip("PROFEASM_URL names no server")
    return Service(url, token=os.environ.get("PROFEASM_TOKEN"))


@pytest.fixture()
def robot(service: Service) -> Iterator[str]:
    name = f"py-{secrets.token_hex(3)}"
    created = create_robot.sync_detailed(client=service.client, body=NewRobot(
        name=name, model=Model.NAO_H25, sample_rate_hz=100))
    assert created.status_code == 201, created.content
    yield name
    delete_robot.sync_detailed(name, client=service.client)


def csv_log(path: Path, n: int, lean: float) -> Path:
    rows = ["t,angle_x,angle_y"] + [f"{k / 100:.2f},0.0,{lean * (k / n) ** 3:.6f}" for k in range(n)]
    path.write_text("\n".join(rows) + "\n")
    return path


#: Two labels of two primitives each; the interpolations into B1 from A1 and into A1 from B2
#: lean past the threshold, so those two orders fall and the task's six others stand.
TASK = {"A1": "a", "A2": "a", "B1": "b", "B2": "b"}
FALLING = {("A1", "B1"), ("B2", "A1")}


def recorded_task(service: Service, robot: str, folder: Path) -> list[list[str]]:
    """Records TASK on `robot` from CSV logs (no simulation) and returns its eight candidates."""
    for name, label in TASK.items():
        service.http.post(f"/v1/robots/{robot}/primitives", json={"name": name, "labels": [label]}).raise_for_status()
        for kind in ("single", "start_single"):
            service.upload_log(robot, csv_log(folder / "single.csv", 100, 0.05), kind=kind, primitive=name)
    pairs = [(a, b) for a in TASK for b in TASK if TASK[a] != TASK[b]]
    for n, (a, b) in enumerate(pairs):
        lean = 1.2 if (a, b) in FALLING else 0.02 * (n + 1)
        service.upload_log(robot, csv_log(folder / "pair.csv", 30, lean), kind="interpolation", from_=a, to=b)
    return [list(pair) for pair in pairs]


def test_a_prediction_carries_only_the_fields_asked_for(service: Service, robot: str, tmp_path: Path) -> None:
    candidates = recorded_task(service, robot, tmp_path)
    full = service.predict(robot, candidates).results
    assert [r.falls for r in full] == [tuple(c) in FALLING for c in candidates]
    for fields in (["falls", "p_fall"], [ResultField.FALLS, ResultField.P_FALL]):
        chosen = service.predict(robot, candidates, fields=fields).results
        assert [r.to_dict() for r in chosen] == [{"falls": r.falls, "p_fall": r.p_fall} for r in full]
        for r in chosen:
            assert all(getattr(r, f.value) is UNSET for f in ResultField if f not in fields), r
    with pytest.raises(ValueError):
        service.predict(robot, candidates, fields=["falls", "p_falls"])
    with pytest.raises(TypeError):
        service.predict(robot, candidates, fields="falls")


def test_repairs_stand_best_first_without_the_sequence(service: Service, robot: str, tmp_path: Path) -> None:
    candidates = recorded_task(service, robot, tmp_path)
    answer = service.repairs(robot, ["A1", "B1"], k=10)
    assert answer.labels == ["a", "b"] and answer.candidates == 8 and answer.exhausted
    assert answer.missing == [] and answer.reason, "fewer than k repairs, and the answer says why"
    repairs = [r.sequence for r in answer.repairs]
    p_falls = [r.p_fall for r in answer.repairs]
    assert p_falls == sorted(p_falls), "best first"
    # Exactly the other candidates a prediction says stand, with the probability it gives them.
    predicted = dict(zip(map(tuple, candidates), service.predict(robot, candidates).results))
    assert sorted(repairs) == sorted(c for c in candidates if c != ["A1", "B1"] and not predicted[tuple(c)].falls)
    for r in answer.repairs:
        assert r.p_fall == pytest.approx(predicted[tuple(r.sequence)].p_fall), r
    fixed = service.repairs(robot, ["A1", "B1"], k=2, any_order=False)
    assert [r.sequence for r in fixed.repairs] == [s for s in repairs if s[0].startswith("A")][:2]


def test_a_folder_of_motions_imports_and_logs_upload_gzipped(service: Service, robot: str, tmp_path: Path) -> None:
    imported = service.import_folder(robot, FIXTURES, labels=["demo"])
    names = [p.name for p in imported]
    assert names == sorted(p.stem for p in FIXTURES.glob("*.motion"))
    assert all(p.labels == ["demo"] for p in imported)
    first = names[0]
    stored = service.upload_log(robot, csv_log(tmp_path / "a.csv", 50, 0.1), kind="single", primitive=first)
    assert (stored.samples, stored.iteration) == (50, 1)
    with pytest.raises(ProblemError) as refused:
        service.upload_log(robot, csv_log(tmp_path / "b.csv", 5, 0.1), kind="single", primitive="Nope")
    assert refused.value.status == 422
    assert refused.value.problem["type"].startswith("urn:profeasm:problem:"), refused.value.problem
    with pytest.raises(ValueError):
        service.upload_log(robot, tmp_path / "log.txt", kind="single", primitive=first)


def test_a_trials_bag_uploads_back_as_a_recording(service: Service, robot: str, tmp_path: Path) -> None:
    primitive = service.import_motion(robot, FIXTURES / "HandWave.motion", name="Wave")
    angles = [0.01 * math.sin(k / 5) for k in range(40)]
    trial = create_trial.sync_detailed(robot, client=service.client, body=NewTrial(
        sequence=[primitive.name], fell=False, angle_x=angles, angle_y=angles))
    assert isinstance(trial.parsed, Trial), trial.content
    bag = export_trial_bag.sync_detailed(robot, trial.parsed.id, client=service.client)
    path = tmp_path / "trial.mcap"
    path.write_bytes(bag.content)
    stored = service.upload_log(robot, path, kind="single", primitive="Wave")
    assert stored.samples == 40


def test_jobs_are_waited_for_with_progress_then_predicted_and_searched(service: Service, robot: str) -> None:
    for name, lean in [("Up", 0.0), ("Down", 0.3)]:
        service.http.post(f"/v1/robots/{robot}/primitives", json={
            "name": name, "labels": [name.lower()],
            "keyframes": [{"duration_s": 0.3, "joints": {"HeadPitch": lean}}]}).raise_for_status()
    queued = queue_simulations.sync_detailed(robot, client=service.client, body=SimulationRequest.from_dict(
        {"fill": "missing", "iterations": 1, "seed": 3}))
    assert queued.status_code == 202 and isinstance(queued.parsed, QueuedJobs)
    seen: list[Job] = []
    for job in queued.parsed.jobs:
        done = service.wait_for_job(job.id, progress=seen.append, timeout_s=300)
        assert done.completed == done.iterations == 1
    assert seen, "progress is told at least once per job"
    predicted = service.predict(robot, [["Up", "Down"], ["Down", "Up"]])
    assert [r.sequence for r in predicted.results] == [["Up", "Down"], ["Down", "Up"]]
    found = service.search(robot, ["up", "down"], k=2)
    assert all(set(r.sequence) == {"Up", "Down"} for r in found.results)
    # A cancelled job is not waited for forever.
    queued = queue_simulations.sync_detailed(robot, client=service.client, body=SimulationRequest.from_dict(
        {"kind": "sequence", "sequence": ["Up", "Down"], "iterations": 100}))
    assert isinstance(queued.parsed, QueuedJobs), queued.content
    job = queued.parsed.jobs[0]
    service.http.delete(f"/v1/jobs/{job.id}").raise_for_status()
    with pytest.raises(JobFailed):
        service.wait_for_job(job.id, timeout_s=60)
