"""A ProFeaSM server, with the operations that take files, wait, or want plain lists."""

from __future__ import annotations

import gzip
import json
import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any, TypeVar
from urllib.parse import quote

import httpx

from profeasm_client import AuthenticatedClient
from profeasm_client.api.jobs import get_job
from profeasm_client.api.predictions import predict_falls, repair_sequence, search_safest
from profeasm_client.models import (
    Job,
    JobStatus,
    PredictionParams,
    PredictionRequest,
    PredictionResponse,
    Primitive,
    RecordingSummary,
    RepairRequest,
    RepairRequestOrder,
    RepairResponse,
    ResultField,
    SearchRequest,
    SearchRequestOrder,
    SearchResponse,
)
from profeasm_client.types import Response

#: Body-angle logs by file suffix: what `upload_log` sends them as.
LOG_TYPES = {".csv": "text/csv", ".mcap": "application/x-mcap"}
#: Keyframe files by suffix: what `import_motion` sends them as.
MOTION_TYPES = {
    ".motion": "text/x-webots-motion",
    ".py": "text/x-choregraphe-python",
    ".xar": "application/x-choregraphe-xar",
    ".anim": "application/x-choregraphe-xar",
}
#: The longest a single long-poll asks the server to wait (the server allows 60 s).
LONG_POLL_S = 30.0


class ProblemError(Exception):
    """The service refused or failed a request; `problem` is its RFC 9457 document."""

    def __init__(self, status: int, problem: dict[str, Any]) -> None:
        self.status = status
        self.problem = problem
        super().__init__(f"{status} {problem.get('type', '')}: {problem.get('detail', '')}")


class JobFailed(Exception):
    """A job waited for ended failed or cancelled; `job` is how it ended."""

    def __init__(self, job: Job) -> None:
        self.job = job
        super().__init__(f"job {job.id} {job.status.value}: {job.error or 'no error given'}")


def _problem(response: httpx.Response | Response[Any]) -> ProblemError:
    """The answer as a ProblemError: its problem document, or the start of whatever it was."""
    try:
        body = json.loads(response.content)
    except ValueError:
        body = None
    if not isinstance(body, dict):
        body = {"detail": response.content[:300].decode("utf-8", "replace")}
    return ProblemError(int(response.status_code), body)


Model = TypeVar("Model")


def _parsed(response: Response[Any], status: int, model: type[Model]) -> Model:
    """The parsed model of a generated call's answer, or the problem raised."""
    if response.status_code != status or not isinstance(response.parsed, model):
        raise _problem(response)
    return response.parsed


class Service:
    """One ProFeaSM server.

    `client` is the generated client (``profeasm_client``) for everything else: pass it as
    ``client=`` to any generated function.

    >>> service = Service("http://127.0.0.1:8080")            # doctest: +SKIP
    >>> service.upload_log("nao", "wave.csv", kind="single", primitive="Wave")  # doctest: +SKIP
    """

    def __init__(self, base_url: str, token: str | None = None, timeout_s: float = 120.0) -> None:
        # Long-polls wait up to LONG_POLL_S; the timeout must outlast them.
        timeout = httpx.Timeout(max(timeout_s, LONG_POLL_S + 10))
        # Always an AuthenticatedClient, the type every generated function takes. Without a
        # token it gets its own httpx client, so it sends no Authorization header at all.
        self.client = AuthenticatedClient(base_url=base_url, token=token or "", timeout=timeout)
        if not token:
            self.client.set_httpx_client(httpx.Client(base_url=base_url, timeout=timeout))

    @property
    def http(self) -> httpx.Client:
        """The generated client's httpx client: the base URL and the token are set."""
        return self.client.get_httpx_client()

    def _post_file(self, path: str, params: dict[str, Any], body: bytes, headers: dict[str, str]) -> dict[str, Any]:
        response = self.http.post(path, params={k: v for k, v in params.items() if v is not None},
                                  content=body, headers=headers)
        created = response.json() if response.status_code == 201 else None
        if not isinstance(created, dict):
            raise _problem(response)
        return created

    def upload_log(
        self,
        robot: str,
        path: str | Path,
        *,
        kind: str,
        primitive: str | None = None,
        from_: str | None = None,
        to: str | None = None,
        topic: str | None = None,
        delimiter: str | None = None,
        compress: bool = True,
    ) -> RecordingSummary:
        """Stores a recording read from a body-angle log: a CSV file (``.csv``, or
        ``.csv.gz`` already gzipped) or a ROS 2 bag (``.mcap``, with `topic` when it has
        several IMU topics). `kind` and the primitives say what it is a recording of, as the
        API's query does (`from_` for ``from``). CSV is sent gzipped unless `compress` is
        false; the server counts its body limit on the uncompressed size."""
        path = Path(path)
        gzipped = path.suffix == ".gz"
        suffix = Path(path.stem).suffix if gzipped else path.suffix
        media_type = LOG_TYPES.get(suffix.lower())
        if media_type is None:
            raise ValueError(f"{path}: not a .csv, .csv.gz or .mcap log")
        body = path.read_bytes()
        headers = {"Content-Type": media_type}
        if gzipped or (compress and media_type == "text/csv"):
            body = body if gzipped else gzip.compress(body)
            headers["Content-Encoding"] = "gzip"
        params = {"kind": kind, "primitive": primitive, "from": from_, "to": to,
                  "topic": topic, "delimiter": delimiter}
        created = self._post_file(f"/v1/robots/{quote(robot, safe='')}/recordings", params, body, headers)
        return RecordingSummary.from_dict(created)

    def import_motion(
        self,
        robot: str,
        path: str | Path,
        *,
        name: str | None = None,
        labels: Iterable[str] = (),
        timeline: str | None = None,
        part: str | None = None,
    ) -> Primitive:
        """Imports a keyframe file as a primitive named `name` (the file's stem when not given):
        Webots ``.motion``, Choregraphe ``.py`` export, ``.xar`` or ``.anim``. `timeline` and
        `part` choose among several motions in one file (a 422 lists them otherwise)."""
        path = Path(path)
        media_type = MOTION_TYPES.get(path.suffix.lower())
        if media_type is None:
            raise ValueError(f"{path}: not a {', '.join(MOTION_TYPES)} file")
        params = {"name": name or path.stem, "labels": ",".join(labels) or None,
                  "timeline": timeline, "part": part}
        created = self._post_file(f"/v1/robots/{quote(robot, safe='')}/primitives", params,
                                  path.read_bytes(), {"Content-Type": media_type})
        return Primitive.from_dict(created)

    def import_folder(self, robot: str, folder: str | Path, *, labels: Iterable[str] = ()) -> list[Primitive]:
        """Imports every keyframe file of `folder` (not its subfolders), in name order, each
        named by its stem. Stops at the first file the service refuses (ProblemError)."""
        files = sorted(p for p in Path(folder).iterdir() if p.is_file() and p.suffix.lower() in MOTION_TYPES)
        labels = list(labels)
        return [self.import_motion(robot, path, labels=labels) for path in files]

    def wait_for_job(
        self,
        job_id: int,
        *,
        progress: Callable[[Job], None] | None = None,
        timeout_s: float | None = None,
    ) -> Job:
        """Waits until the job ends and returns it; `progress` is called with the job each time
        it changes. Each request long-polls (the server answers when the job changes), so this
        does not poll. Raises JobFailed if it fails or is cancelled, TimeoutError after
        `timeout_s`."""
        deadline = None if timeout_s is None else time.monotonic() + timeout_s
        last: tuple[Any, ...] | None = None
        while True:
            wait = LONG_POLL_S if deadline is None else max(0.0, min(LONG_POLL_S, deadline - time.monotonic()))
            job = _parsed(get_job.sync_detailed(job_id, client=self.client, wait=wait), 200, Job)
            seen = (job.status, job.completed, job.attempts, job.error)
            if progress is not None and seen != last:
                progress(job)
            last = seen
            if job.status == JobStatus.SUCCEEDED:
                return job
            if job.status in (JobStatus.FAILED, JobStatus.CANCELLED):
                raise JobFailed(job)
            if deadline is not None and time.monotonic() >= deadline:
                raise TimeoutError(f"job {job_id} is still {job.status.value} after {timeout_s} s")

    def predict(
        self,
        robot: str,
        sequences: Sequence[Sequence[str]],
        *,
        params: PredictionParams | None = None,
        fields: Sequence[ResultField | str] | None = None,
    ) -> PredictionResponse:
        """Predicts whether the robot falls during each sequence (lists of primitive names).

        `fields` names the keys each result carries, as ResultField members or their names
        (``["falls", "p_fall"]`` is what a planner scoring many candidates needs); the
        others are UNSET. Every key when not given. A name that is not a ResultField raises
        ValueError before anything is sent."""
        body = PredictionRequest(sequences=[list(s) for s in sequences])
        if params is not None:
            body.params = params
        if fields is not None:
            if isinstance(fields, str):
                raise TypeError("fields is a sequence of field names, not one name")
            body.fields = [ResultField(f) for f in fields]
        return _parsed(predict_falls.sync_detailed(robot, client=self.client, body=body), 200, PredictionResponse)

    def search(
        self,
        robot: str,
        labels: Sequence[str],
        *,
        k: int = 10,
        any_order: bool = True,
        exclude_primitives: Sequence[str] = (),
    ) -> SearchResponse:
        """The `k` sequences least likely to fall that express `labels` (in any order, or in the
        one given), found by the server without enumerating every candidate."""
        body = SearchRequest(
            labels=list(labels),
            k=k,
            order=SearchRequestOrder.ANY if any_order else SearchRequestOrder.FIXED,
            exclude_primitives=list(exclude_primitives),
        )
        return _parsed(search_safest.sync_detailed(robot, client=self.client, body=body), 200, SearchResponse)

    def repairs(
        self,
        robot: str,
        sequence: Sequence[str],
        *,
        any_order: bool = True,
        k: int = 3,
        params: PredictionParams | None = None,
        labels: Sequence[str] | None = None,
    ) -> RepairResponse:
        """Up to `k` other sequences of `sequence`'s task (its labels, one primitive per label)
        that are predicted to stand, lowest ``p_fall`` first. The task's labels keep their
        order unless `any_order`; `labels` names the one each position expresses when a
        primitive carries several. Fewer than `k` is not an error: the answer's ``reason``
        says why, and ``missing`` lists the recordings the candidates lack."""
        body = RepairRequest(
            sequence=list(sequence),
            order=RepairRequestOrder.ANY if any_order else RepairRequestOrder.FIXED,
            k=k,
        )
        if params is not None:
            body.params = params
        if labels is not None:
            body.labels = list(labels)
        return _parsed(repair_sequence.sync_detailed(robot, client=self.client, body=body), 200, RepairResponse)
