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
from profeasm_client.models import Job, Model, NewRobot, NewTrial, QueuedJobs, SimulationRequest, Trial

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
