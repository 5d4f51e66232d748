from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.experiment import Experiment
from ...models.experiment_request import ExperimentRequest
from ...models.problem import Problem
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    body: ExperimentRequest,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/experiments".format(robot=quote(str(robot), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Experiment | Problem | None:
    if response.status_code == 202:
        response_202 = Experiment.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Experiment | Problem]:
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
    body: ExperimentRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[Experiment | Problem]:
    """ Run the charades experiment on the robot's library

     Runs the paper's charades protocol (Section 4) on the robot's own primitives, with
    its model, initial pose, velocity fraction and interpolation as registered, in the
    background. The answer is 202 with the experiment (status `queued`) and its
    Location; follow it with `GET` until its status is final.

    **Protocol.** The sequences are those of `labels`: one primitive per label, the
    labels in any order (only primitives with keyframes take part). The stages, which
    `stage` and `progress` show as they run:
    1. `singles`: each primitive alone, `runs` seeded runs simulated directly (a check
       of the library's premise that no primitive falls alone; not stored);
    2. `recordings`: every recording key the sequences need is topped up to
       `iterations` iterations by simulation jobs (keys that have them already get
       none), progress in stored iterations;
    3. `trials`: every sequence executed `runs` times by one `sequence` job each,
       storing the trials that are the truth;
    4. `fidelity` (only with `fidelity_check`): the trials run again at the 1 kHz
       reference, each sequence's first runs until its majority there is decided;
    5. `evaluation`: an evaluation over inertial multipliers 10, 20, …, 300 against this
       experiment's own trials only, with a held-out calibration (4 folds, fewer for
       fewer sequences), stored like `POST …/evaluations` stores one.

    The jobs are ordinary jobs of the robot (`GET …/jobs`), run by the worker pool of
    any process on the database; the runs' seeds derive from `seed`, so the same
    request on the same library and build gives the same report.

    **Rules.** A robot has at most one experiment that has not ended (409 otherwise).
    The robot must be of a model the simulator knows and have labelled primitives with
    keyframes; every label must be carried by one of them, none given twice, and the
    labels may generate at most `max_sequences` sequences. Violations are 422
    `invalid-input` with pointers (`/labels/1`, `/runs`, `/max_sequences`), all the
    field ranges reported together.

    **Ending.** A job that fails or is cancelled fails the experiment (its `error` says
    which); a failed or cancelled experiment cancels its jobs that have not ended.
    Experiments are not resumed: one whose process shut down or crashed is failed (at
    shutdown at once, after a crash once its lease of `--lease-seconds` expires), and a
    new POST runs the protocol again (recordings already made count). Deleting the robot
    deletes its experiments.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (ExperimentRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Experiment | Problem]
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
    body: ExperimentRequest,
    idempotency_key: str | Unset = UNSET,

) -> Experiment | Problem | None:
    """ Run the charades experiment on the robot's library

     Runs the paper's charades protocol (Section 4) on the robot's own primitives, with
    its model, initial pose, velocity fraction and interpolation as registered, in the
    background. The answer is 202 with the experiment (status `queued`) and its
    Location; follow it with `GET` until its status is final.

    **Protocol.** The sequences are those of `labels`: one primitive per label, the
    labels in any order (only primitives with keyframes take part). The stages, which
    `stage` and `progress` show as they run:
    1. `singles`: each primitive alone, `runs` seeded runs simulated directly (a check
       of the library's premise that no primitive falls alone; not stored);
    2. `recordings`: every recording key the sequences need is topped up to
       `iterations` iterations by simulation jobs (keys that have them already get
       none), progress in stored iterations;
    3. `trials`: every sequence executed `runs` times by one `sequence` job each,
       storing the trials that are the truth;
    4. `fidelity` (only with `fidelity_check`): the trials run again at the 1 kHz
       reference, each sequence's first runs until its majority there is decided;
    5. `evaluation`: an evaluation over inertial multipliers 10, 20, …, 300 against this
       experiment's own trials only, with a held-out calibration (4 folds, fewer for
       fewer sequences), stored like `POST …/evaluations` stores one.

    The jobs are ordinary jobs of the robot (`GET …/jobs`), run by the worker pool of
    any process on the database; the runs' seeds derive from `seed`, so the same
    request on the same library and build gives the same report.

    **Rules.** A robot has at most one experiment that has not ended (409 otherwise).
    The robot must be of a model the simulator knows and have labelled primitives with
    keyframes; every label must be carried by one of them, none given twice, and the
    labels may generate at most `max_sequences` sequences. Violations are 422
    `invalid-input` with pointers (`/labels/1`, `/runs`, `/max_sequences`), all the
    field ranges reported together.

    **Ending.** A job that fails or is cancelled fails the experiment (its `error` says
    which); a failed or cancelled experiment cancels its jobs that have not ended.
    Experiments are not resumed: one whose process shut down or crashed is failed (at
    shutdown at once, after a crash once its lease of `--lease-seconds` expires), and a
    new POST runs the protocol again (recordings already made count). Deleting the robot
    deletes its experiments.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (ExperimentRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Experiment | Problem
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
    body: ExperimentRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[Experiment | Problem]:
    """ Run the charades experiment on the robot's library

     Runs the paper's charades protocol (Section 4) on the robot's own primitives, with
    its model, initial pose, velocity fraction and interpolation as registered, in the
    background. The answer is 202 with the experiment (status `queued`) and its
    Location; follow it with `GET` until its status is final.

    **Protocol.** The sequences are those of `labels`: one primitive per label, the
    labels in any order (only primitives with keyframes take part). The stages, which
    `stage` and `progress` show as they run:
    1. `singles`: each primitive alone, `runs` seeded runs simulated directly (a check
       of the library's premise that no primitive falls alone; not stored);
    2. `recordings`: every recording key the sequences need is topped up to
       `iterations` iterations by simulation jobs (keys that have them already get
       none), progress in stored iterations;
    3. `trials`: every sequence executed `runs` times by one `sequence` job each,
       storing the trials that are the truth;
    4. `fidelity` (only with `fidelity_check`): the trials run again at the 1 kHz
       reference, each sequence's first runs until its majority there is decided;
    5. `evaluation`: an evaluation over inertial multipliers 10, 20, …, 300 against this
       experiment's own trials only, with a held-out calibration (4 folds, fewer for
       fewer sequences), stored like `POST …/evaluations` stores one.

    The jobs are ordinary jobs of the robot (`GET …/jobs`), run by the worker pool of
    any process on the database; the runs' seeds derive from `seed`, so the same
    request on the same library and build gives the same report.

    **Rules.** A robot has at most one experiment that has not ended (409 otherwise).
    The robot must be of a model the simulator knows and have labelled primitives with
    keyframes; every label must be carried by one of them, none given twice, and the
    labels may generate at most `max_sequences` sequences. Violations are 422
    `invalid-input` with pointers (`/labels/1`, `/runs`, `/max_sequences`), all the
    field ranges reported together.

    **Ending.** A job that fails or is cancelled fails the experiment (its `error` says
    which); a failed or cancelled experiment cancels its jobs that have not ended.
    Experiments are not resumed: one whose process shut down or crashed is failed (at
    shutdown at once, after a crash once its lease of `--lease-seconds` expires), and a
    new POST runs the protocol again (recordings already made count). Deleting the robot
    deletes its experiments.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (ExperimentRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Experiment | Problem]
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
    body: ExperimentRequest,
    idempotency_key: str | Unset = UNSET,

) -> Experiment | Problem | None:
    """ Run the charades experiment on the robot's library

     Runs the paper's charades protocol (Section 4) on the robot's own primitives, with
    its model, initial pose, velocity fraction and interpolation as registered, in the
    background. The answer is 202 with the experiment (status `queued`) and its
    Location; follow it with `GET` until its status is final.

    **Protocol.** The sequences are those of `labels`: one primitive per label, the
    labels in any order (only primitives with keyframes take part). The stages, which
    `stage` and `progress` show as they run:
    1. `singles`: each primitive alone, `runs` seeded runs simulated directly (a check
       of the library's premise that no primitive falls alone; not stored);
    2. `recordings`: every recording key the sequences need is topped up to
       `iterations` iterations by simulation jobs (keys that have them already get
       none), progress in stored iterations;
    3. `trials`: every sequence executed `runs` times by one `sequence` job each,
       storing the trials that are the truth;
    4. `fidelity` (only with `fidelity_check`): the trials run again at the 1 kHz
       reference, each sequence's first runs until its majority there is decided;
    5. `evaluation`: an evaluation over inertial multipliers 10, 20, …, 300 against this
       experiment's own trials only, with a held-out calibration (4 folds, fewer for
       fewer sequences), stored like `POST …/evaluations` stores one.

    The jobs are ordinary jobs of the robot (`GET …/jobs`), run by the worker pool of
    any process on the database; the runs' seeds derive from `seed`, so the same
    request on the same library and build gives the same report.

    **Rules.** A robot has at most one experiment that has not ended (409 otherwise).
    The robot must be of a model the simulator knows and have labelled primitives with
    keyframes; every label must be carried by one of them, none given twice, and the
    labels may generate at most `max_sequences` sequences. Violations are 422
    `invalid-input` with pointers (`/labels/1`, `/runs`, `/max_sequences`), all the
    field ranges reported together.

    **Ending.** A job that fails or is cancelled fails the experiment (its `error` says
    which); a failed or cancelled experiment cancels its jobs that have not ended.
    Experiments are not resumed: one whose process shut down or crashed is failed (at
    shutdown at once, after a crash once its lease of `--lease-seconds` expires), and a
    new POST runs the protocol again (recordings already made count). Deleting the robot
    deletes its experiments.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (ExperimentRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Experiment | Problem
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
body=body,
idempotency_key=idempotency_key,

    )).parsed
