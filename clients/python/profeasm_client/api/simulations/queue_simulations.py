from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.problem import Problem
from ...models.queued_jobs import QueuedJobs
from ...models.simulation_request import SimulationRequest
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    body: SimulationRequest,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/simulations".format(robot=quote(str(robot), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | QueuedJobs | None:
    if response.status_code == 200:
        response_200 = QueuedJobs.from_dict(response.json())



        return response_200

    if response.status_code == 202:
        response_202 = QueuedJobs.from_dict(response.json())



        return response_202

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())



        return response_401

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())



        return response_404

    if response.status_code == 409:
        response_409 = Problem.from_dict(response.json())



        return response_409

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())



        return response_413

    if response.status_code == 414:
        response_414 = Problem.from_dict(response.json())



        return response_414

    if response.status_code == 415:
        response_415 = Problem.from_dict(response.json())



        return response_415

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())



        return response_422

    if response.status_code == 431:
        response_431 = Problem.from_dict(response.json())



        return response_431

    if response.status_code == 500:
        response_500 = Problem.from_dict(response.json())



        return response_500

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())



        return response_503

    if response.status_code == 507:
        response_507 = Problem.from_dict(response.json())



        return response_507

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Problem | QueuedJobs]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    robot: str,
    *,
    client: AuthenticatedClient,
    body: SimulationRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | QueuedJobs]:
    """ Queue simulations of recordings or of whole sequences

     Queues simulation jobs and answers 202 with them at once, with their overall
    `progress` and `jobs_url`, the list of exactly these jobs, whose `progress` follows
    them as they run (a fill's overall progress); the simulations run in the
    background (see Simulation in the introduction). Follow a job with
    `GET /v1/jobs/{id}`. The robot must be of a model the simulator knows (`nao-h25` or
    `nao-h21`); an `other` robot gets 422. A request is one of two forms:

    * `{"fill": "missing"}` tops up every recording key of the robot to `iterations`
      recordings (default 10): `single` and `start_single` of every primitive and
      `interpolation` of every ordered pair of distinct primitives. It counts the
      recordings already stored plus the iterations that queued or running jobs of the
      robot will still record, and queues one job per key that falls short, for the
      difference. Keys involving a primitive without keyframes are skipped: it cannot
      be simulated. When nothing is missing the answer is 200 with no jobs and a
      `detail` that says so ("nothing to fill: ..."). A fill names no primitives.
    * `{"kind": ...}` queues one job of that kind: `single` or `start_single` names
      `primitive`; `interpolation` names `from` and `to` (two different primitives);
      `sequence` names `sequence`, 1 to 1000 primitives where none directly follows
      itself. Every named primitive must exist and have keyframes (otherwise 422, not
      404). Exactly the fields of the kind may be given. `iterations` defaults to 10,
      or 1 for `sequence`.

    Giving both `fill` and `kind`, or neither, is 422. `iterations` must be 1 to 100.

    Each job runs its iterations one after the other. Iteration i (from 0) is simulated
    with a seed derived from the job's `seed` and i. For a `kind` request the job's seed
    is the request's `seed`; for a fill, each job's seed is derived from the request's
    `seed` and the job's position in the answer. Without `seed` the server picks one.
    The same seed therefore gives the same recordings. `single`, `start_single` and
    `interpolation` jobs store each iteration as the next recording of their key, with
    `source: simulated` and the iteration's seed. `sequence` jobs store one trial per
    iteration (with the job's id, the iteration's seed and the body angles) and no
    recordings.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (SimulationRequest): Either a fill (`fill: missing`, which names no primitives) or
            one job (`kind` with
            exactly the fields of its kind: `primitive` for `single` and `start_single`, `from`
            and `to` for `interpolation`, `sequence` for `sequence`). The server treats null
            like an absent field.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | QueuedJobs]
     """


    kwargs = _get_kwargs(
        robot=robot,
body=body,
idempotency_key=idempotency_key,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    robot: str,
    *,
    client: AuthenticatedClient,
    body: SimulationRequest,
    idempotency_key: str | Unset = UNSET,

) -> Problem | QueuedJobs | None:
    """ Queue simulations of recordings or of whole sequences

     Queues simulation jobs and answers 202 with them at once, with their overall
    `progress` and `jobs_url`, the list of exactly these jobs, whose `progress` follows
    them as they run (a fill's overall progress); the simulations run in the
    background (see Simulation in the introduction). Follow a job with
    `GET /v1/jobs/{id}`. The robot must be of a model the simulator knows (`nao-h25` or
    `nao-h21`); an `other` robot gets 422. A request is one of two forms:

    * `{"fill": "missing"}` tops up every recording key of the robot to `iterations`
      recordings (default 10): `single` and `start_single` of every primitive and
      `interpolation` of every ordered pair of distinct primitives. It counts the
      recordings already stored plus the iterations that queued or running jobs of the
      robot will still record, and queues one job per key that falls short, for the
      difference. Keys involving a primitive without keyframes are skipped: it cannot
      be simulated. When nothing is missing the answer is 200 with no jobs and a
      `detail` that says so ("nothing to fill: ..."). A fill names no primitives.
    * `{"kind": ...}` queues one job of that kind: `single` or `start_single` names
      `primitive`; `interpolation` names `from` and `to` (two different primitives);
      `sequence` names `sequence`, 1 to 1000 primitives where none directly follows
      itself. Every named primitive must exist and have keyframes (otherwise 422, not
      404). Exactly the fields of the kind may be given. `iterations` defaults to 10,
      or 1 for `sequence`.

    Giving both `fill` and `kind`, or neither, is 422. `iterations` must be 1 to 100.

    Each job runs its iterations one after the other. Iteration i (from 0) is simulated
    with a seed derived from the job's `seed` and i. For a `kind` request the job's seed
    is the request's `seed`; for a fill, each job's seed is derived from the request's
    `seed` and the job's position in the answer. Without `seed` the server picks one.
    The same seed therefore gives the same recordings. `single`, `start_single` and
    `interpolation` jobs store each iteration as the next recording of their key, with
    `source: simulated` and the iteration's seed. `sequence` jobs store one trial per
    iteration (with the job's id, the iteration's seed and the body angles) and no
    recordings.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (SimulationRequest): Either a fill (`fill: missing`, which names no primitives) or
            one job (`kind` with
            exactly the fields of its kind: `primitive` for `single` and `start_single`, `from`
            and `to` for `interpolation`, `sequence` for `sequence`). The server treats null
            like an absent field.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | QueuedJobs
     """


    return sync_detailed(
        robot=robot,
client=client,
body=body,
idempotency_key=idempotency_key,

    ).parsed

async def asyncio_detailed(
    robot: str,
    *,
    client: AuthenticatedClient,
    body: SimulationRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | QueuedJobs]:
    """ Queue simulations of recordings or of whole sequences

     Queues simulation jobs and answers 202 with them at once, with their overall
    `progress` and `jobs_url`, the list of exactly these jobs, whose `progress` follows
    them as they run (a fill's overall progress); the simulations run in the
    background (see Simulation in the introduction). Follow a job with
    `GET /v1/jobs/{id}`. The robot must be of a model the simulator knows (`nao-h25` or
    `nao-h21`); an `other` robot gets 422. A request is one of two forms:

    * `{"fill": "missing"}` tops up every recording key of the robot to `iterations`
      recordings (default 10): `single` and `start_single` of every primitive and
      `interpolation` of every ordered pair of distinct primitives. It counts the
      recordings already stored plus the iterations that queued or running jobs of the
      robot will still record, and queues one job per key that falls short, for the
      difference. Keys involving a primitive without keyframes are skipped: it cannot
      be simulated. When nothing is missing the answer is 200 with no jobs and a
      `detail` that says so ("nothing to fill: ..."). A fill names no primitives.
    * `{"kind": ...}` queues one job of that kind: `single` or `start_single` names
      `primitive`; `interpolation` names `from` and `to` (two different primitives);
      `sequence` names `sequence`, 1 to 1000 primitives where none directly follows
      itself. Every named primitive must exist and have keyframes (otherwise 422, not
      404). Exactly the fields of the kind may be given. `iterations` defaults to 10,
      or 1 for `sequence`.

    Giving both `fill` and `kind`, or neither, is 422. `iterations` must be 1 to 100.

    Each job runs its iterations one after the other. Iteration i (from 0) is simulated
    with a seed derived from the job's `seed` and i. For a `kind` request the job's seed
    is the request's `seed`; for a fill, each job's seed is derived from the request's
    `seed` and the job's position in the answer. Without `seed` the server picks one.
    The same seed therefore gives the same recordings. `single`, `start_single` and
    `interpolation` jobs store each iteration as the next recording of their key, with
    `source: simulated` and the iteration's seed. `sequence` jobs store one trial per
    iteration (with the job's id, the iteration's seed and the body angles) and no
    recordings.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (SimulationRequest): Either a fill (`fill: missing`, which names no primitives) or
            one job (`kind` with
            exactly the fields of its kind: `primitive` for `single` and `start_single`, `from`
            and `to` for `interpolation`, `sequence` for `sequence`). The server treats null
            like an absent field.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | QueuedJobs]
     """


    kwargs = _get_kwargs(
        robot=robot,
body=body,
idempotency_key=idempotency_key,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    robot: str,
    *,
    client: AuthenticatedClient,
    body: SimulationRequest,
    idempotency_key: str | Unset = UNSET,

) -> Problem | QueuedJobs | None:
    """ Queue simulations of recordings or of whole sequences

     Queues simulation jobs and answers 202 with them at once, with their overall
    `progress` and `jobs_url`, the list of exactly these jobs, whose `progress` follows
    them as they run (a fill's overall progress); the simulations run in the
    background (see Simulation in the introduction). Follow a job with
    `GET /v1/jobs/{id}`. The robot must be of a model the simulator knows (`nao-h25` or
    `nao-h21`); an `other` robot gets 422. A request is one of two forms:

    * `{"fill": "missing"}` tops up every recording key of the robot to `iterations`
      recordings (default 10): `single` and `start_single` of every primitive and
      `interpolation` of every ordered pair of distinct primitives. It counts the
      recordings already stored plus the iterations that queued or running jobs of the
      robot will still record, and queues one job per key that falls short, for the
      difference. Keys involving a primitive without keyframes are skipped: it cannot
      be simulated. When nothing is missing the answer is 200 with no jobs and a
      `detail` that says so ("nothing to fill: ..."). A fill names no primitives.
    * `{"kind": ...}` queues one job of that kind: `single` or `start_single` names
      `primitive`; `interpolation` names `from` and `to` (two different primitives);
      `sequence` names `sequence`, 1 to 1000 primitives where none directly follows
      itself. Every named primitive must exist and have keyframes (otherwise 422, not
      404). Exactly the fields of the kind may be given. `iterations` defaults to 10,
      or 1 for `sequence`.

    Giving both `fill` and `kind`, or neither, is 422. `iterations` must be 1 to 100.

    Each job runs its iterations one after the other. Iteration i (from 0) is simulated
    with a seed derived from the job's `seed` and i. For a `kind` request the job's seed
    is the request's `seed`; for a fill, each job's seed is derived from the request's
    `seed` and the job's position in the answer. Without `seed` the server picks one.
    The same seed therefore gives the same recordings. `single`, `start_single` and
    `interpolation` jobs store each iteration as the next recording of their key, with
    `source: simulated` and the iteration's seed. `sequence` jobs store one trial per
    iteration (with the job's id, the iteration's seed and the body angles) and no
    recordings.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (SimulationRequest): Either a fill (`fill: missing`, which names no primitives) or
            one job (`kind` with
            exactly the fields of its kind: `primitive` for `single` and `start_single`, `from`
            and `to` for `interpolation`, `sequence` for `sequence`). The server treats null
            like an absent field.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | QueuedJobs
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
body=body,
idempotency_key=idempotency_key,

    )).parsed
