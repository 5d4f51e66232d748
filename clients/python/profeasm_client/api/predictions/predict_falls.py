from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.prediction_request import PredictionRequest
from ...models.prediction_response import PredictionResponse
from ...models.problem import Problem
from ...models.queued_jobs import QueuedJobs
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    body: PredictionRequest,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/predictions".format(robot=quote(str(robot), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> PredictionResponse | Problem | QueuedJobs | None:
    if response.status_code == 200:
        response_200 = PredictionResponse.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[PredictionResponse | Problem | QueuedJobs]:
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
    body: PredictionRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[PredictionResponse | Problem | QueuedJobs]:
    """ Predict whether sequences of primitives make the robot fall

     Predicts, for each sequence P1 … Pn, whether executing it makes the robot fall. The
    prediction stitches `single` of P1 together with, for each later Pi, the
    `interpolation` from P(i−1) to Pi and the `start_single` of Pi. Where a key has
    several iterations, the one closest to their median is used. Every needed recording
    must exist. What happens when some are missing depends on `missing`:
    * `fail` (the default): the answer is 422 `missing-recordings`, which lists all
      missing keys.
    * `simulate`: the service queues simulation jobs for the missing keys and answers
      202 with them (QueuedJobs) instead of predicting. Each missing key is filled up to
      `iterations` recordings (1 to 100, default 10), counting the iterations that
      queued or running jobs will record already, so `jobs` is empty when earlier jobs
      cover every missing key. Ask again once the jobs have succeeded. This needs a
      robot the simulator knows and keyframes on every primitive of the missing keys;
      otherwise the answer is 422 `invalid-input`. `iterations` is only used (and
      checked) when simulations are queued.

    **Which sequences.** Give exactly one of `sequences` and `generate`; giving both or
    neither is 422 `invalid-input`.
    * `sequences` is a list of 1 to 100000 sequences, each of 1 to 1000 primitive names.
      A primitive may not follow itself.
    * `generate` lists every sequence that expresses each of the given labels exactly
      once, with one primitive per label. Two neighbouring primitives may not share any
      label. With `order: any` (the default) the labels may come in every order; with
      `fixed` they come in the given order. For the paper's charades task (three labels,
      two primitives each, any order) that is 2×2×2×3! = 48 sequences. The order of the
      enumeration is deterministic. Enumerations of more than 100000 sequences are
      refused (422). So are more than 12 labels with `any` or 64 with `fixed`.

    **Results** come in request order (or enumeration order for `generate`), one per
    sequence, with the effective parameters echoed back.

    **Parameters** (`params`, all optional) default to the paper's values:
    `inertial_multiplier` 90, `fallen_threshold` 1.0, `acc_threshold` 0.005,
    `step_multiplier_dec` 0.001 and `axis` `y`. With `axis: both` a sequence falls if
    either axis falls, and `fall_axis` says which axis fell first (`x` on a tie).

    **Trajectories** are returned only with `include_trajectories: true`, and then for at
    most 1000 sequences. `predicted` (the predicted body angle) and `stitched` (the
    stitched recordings) have equal length. Both include the recorded `single_{P1}` part.
    With `axis: both`, `predicted`/`stitched` carry angle Y and `predicted_x`/`stitched_x`
    carry angle X. Otherwise they carry the chosen axis and the `_x` fields are absent.

    Unknown fields anywhere in the body are errors (422).

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (PredictionRequest): Give exactly one of `sequences` and `generate`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[PredictionResponse | Problem | QueuedJobs]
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
    body: PredictionRequest,
    idempotency_key: str | Unset = UNSET,

) -> PredictionResponse | Problem | QueuedJobs | None:
    """ Predict whether sequences of primitives make the robot fall

     Predicts, for each sequence P1 … Pn, whether executing it makes the robot fall. The
    prediction stitches `single` of P1 together with, for each later Pi, the
    `interpolation` from P(i−1) to Pi and the `start_single` of Pi. Where a key has
    several iterations, the one closest to their median is used. Every needed recording
    must exist. What happens when some are missing depends on `missing`:
    * `fail` (the default): the answer is 422 `missing-recordings`, which lists all
      missing keys.
    * `simulate`: the service queues simulation jobs for the missing keys and answers
      202 with them (QueuedJobs) instead of predicting. Each missing key is filled up to
      `iterations` recordings (1 to 100, default 10), counting the iterations that
      queued or running jobs will record already, so `jobs` is empty when earlier jobs
      cover every missing key. Ask again once the jobs have succeeded. This needs a
      robot the simulator knows and keyframes on every primitive of the missing keys;
      otherwise the answer is 422 `invalid-input`. `iterations` is only used (and
      checked) when simulations are queued.

    **Which sequences.** Give exactly one of `sequences` and `generate`; giving both or
    neither is 422 `invalid-input`.
    * `sequences` is a list of 1 to 100000 sequences, each of 1 to 1000 primitive names.
      A primitive may not follow itself.
    * `generate` lists every sequence that expresses each of the given labels exactly
      once, with one primitive per label. Two neighbouring primitives may not share any
      label. With `order: any` (the default) the labels may come in every order; with
      `fixed` they come in the given order. For the paper's charades task (three labels,
      two primitives each, any order) that is 2×2×2×3! = 48 sequences. The order of the
      enumeration is deterministic. Enumerations of more than 100000 sequences are
      refused (422). So are more than 12 labels with `any` or 64 with `fixed`.

    **Results** come in request order (or enumeration order for `generate`), one per
    sequence, with the effective parameters echoed back.

    **Parameters** (`params`, all optional) default to the paper's values:
    `inertial_multiplier` 90, `fallen_threshold` 1.0, `acc_threshold` 0.005,
    `step_multiplier_dec` 0.001 and `axis` `y`. With `axis: both` a sequence falls if
    either axis falls, and `fall_axis` says which axis fell first (`x` on a tie).

    **Trajectories** are returned only with `include_trajectories: true`, and then for at
    most 1000 sequences. `predicted` (the predicted body angle) and `stitched` (the
    stitched recordings) have equal length. Both include the recorded `single_{P1}` part.
    With `axis: both`, `predicted`/`stitched` carry angle Y and `predicted_x`/`stitched_x`
    carry angle X. Otherwise they carry the chosen axis and the `_x` fields are absent.

    Unknown fields anywhere in the body are errors (422).

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (PredictionRequest): Give exactly one of `sequences` and `generate`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        PredictionResponse | Problem | QueuedJobs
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
    body: PredictionRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[PredictionResponse | Problem | QueuedJobs]:
    """ Predict whether sequences of primitives make the robot fall

     Predicts, for each sequence P1 … Pn, whether executing it makes the robot fall. The
    prediction stitches `single` of P1 together with, for each later Pi, the
    `interpolation` from P(i−1) to Pi and the `start_single` of Pi. Where a key has
    several iterations, the one closest to their median is used. Every needed recording
    must exist. What happens when some are missing depends on `missing`:
    * `fail` (the default): the answer is 422 `missing-recordings`, which lists all
      missing keys.
    * `simulate`: the service queues simulation jobs for the missing keys and answers
      202 with them (QueuedJobs) instead of predicting. Each missing key is filled up to
      `iterations` recordings (1 to 100, default 10), counting the iterations that
      queued or running jobs will record already, so `jobs` is empty when earlier jobs
      cover every missing key. Ask again once the jobs have succeeded. This needs a
      robot the simulator knows and keyframes on every primitive of the missing keys;
      otherwise the answer is 422 `invalid-input`. `iterations` is only used (and
      checked) when simulations are queued.

    **Which sequences.** Give exactly one of `sequences` and `generate`; giving both or
    neither is 422 `invalid-input`.
    * `sequences` is a list of 1 to 100000 sequences, each of 1 to 1000 primitive names.
      A primitive may not follow itself.
    * `generate` lists every sequence that expresses each of the given labels exactly
      once, with one primitive per label. Two neighbouring primitives may not share any
      label. With `order: any` (the default) the labels may come in every order; with
      `fixed` they come in the given order. For the paper's charades task (three labels,
      two primitives each, any order) that is 2×2×2×3! = 48 sequences. The order of the
      enumeration is deterministic. Enumerations of more than 100000 sequences are
      refused (422). So are more than 12 labels with `any` or 64 with `fixed`.

    **Results** come in request order (or enumeration order for `generate`), one per
    sequence, with the effective parameters echoed back.

    **Parameters** (`params`, all optional) default to the paper's values:
    `inertial_multiplier` 90, `fallen_threshold` 1.0, `acc_threshold` 0.005,
    `step_multiplier_dec` 0.001 and `axis` `y`. With `axis: both` a sequence falls if
    either axis falls, and `fall_axis` says which axis fell first (`x` on a tie).

    **Trajectories** are returned only with `include_trajectories: true`, and then for at
    most 1000 sequences. `predicted` (the predicted body angle) and `stitched` (the
    stitched recordings) have equal length. Both include the recorded `single_{P1}` part.
    With `axis: both`, `predicted`/`stitched` carry angle Y and `predicted_x`/`stitched_x`
    carry angle X. Otherwise they carry the chosen axis and the `_x` fields are absent.

    Unknown fields anywhere in the body are errors (422).

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (PredictionRequest): Give exactly one of `sequences` and `generate`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[PredictionResponse | Problem | QueuedJobs]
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
    body: PredictionRequest,
    idempotency_key: str | Unset = UNSET,

) -> PredictionResponse | Problem | QueuedJobs | None:
    """ Predict whether sequences of primitives make the robot fall

     Predicts, for each sequence P1 … Pn, whether executing it makes the robot fall. The
    prediction stitches `single` of P1 together with, for each later Pi, the
    `interpolation` from P(i−1) to Pi and the `start_single` of Pi. Where a key has
    several iterations, the one closest to their median is used. Every needed recording
    must exist. What happens when some are missing depends on `missing`:
    * `fail` (the default): the answer is 422 `missing-recordings`, which lists all
      missing keys.
    * `simulate`: the service queues simulation jobs for the missing keys and answers
      202 with them (QueuedJobs) instead of predicting. Each missing key is filled up to
      `iterations` recordings (1 to 100, default 10), counting the iterations that
      queued or running jobs will record already, so `jobs` is empty when earlier jobs
      cover every missing key. Ask again once the jobs have succeeded. This needs a
      robot the simulator knows and keyframes on every primitive of the missing keys;
      otherwise the answer is 422 `invalid-input`. `iterations` is only used (and
      checked) when simulations are queued.

    **Which sequences.** Give exactly one of `sequences` and `generate`; giving both or
    neither is 422 `invalid-input`.
    * `sequences` is a list of 1 to 100000 sequences, each of 1 to 1000 primitive names.
      A primitive may not follow itself.
    * `generate` lists every sequence that expresses each of the given labels exactly
      once, with one primitive per label. Two neighbouring primitives may not share any
      label. With `order: any` (the default) the labels may come in every order; with
      `fixed` they come in the given order. For the paper's charades task (three labels,
      two primitives each, any order) that is 2×2×2×3! = 48 sequences. The order of the
      enumeration is deterministic. Enumerations of more than 100000 sequences are
      refused (422). So are more than 12 labels with `any` or 64 with `fixed`.

    **Results** come in request order (or enumeration order for `generate`), one per
    sequence, with the effective parameters echoed back.

    **Parameters** (`params`, all optional) default to the paper's values:
    `inertial_multiplier` 90, `fallen_threshold` 1.0, `acc_threshold` 0.005,
    `step_multiplier_dec` 0.001 and `axis` `y`. With `axis: both` a sequence falls if
    either axis falls, and `fall_axis` says which axis fell first (`x` on a tie).

    **Trajectories** are returned only with `include_trajectories: true`, and then for at
    most 1000 sequences. `predicted` (the predicted body angle) and `stitched` (the
    stitched recordings) have equal length. Both include the recorded `single_{P1}` part.
    With `axis: both`, `predicted`/`stitched` carry angle Y and `predicted_x`/`stitched_x`
    carry angle X. Otherwise they carry the chosen axis and the `_x` fields are absent.

    Unknown fields anywhere in the body are errors (422).

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (PredictionRequest): Give exactly one of `sequences` and `generate`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        PredictionResponse | Problem | QueuedJobs
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
body=body,
idempotency_key=idempotency_key,

    )).parsed
