from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.new_trial import NewTrial
from ...models.problem import Problem
from ...models.trial import Trial
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    body: NewTrial,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/trials".format(robot=quote(str(robot), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | Trial | None:
    if response.status_code == 201:
        response_201 = Trial.from_dict(response.json())



        return response_201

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Problem | Trial]:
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
    body: NewTrial,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | Trial]:
    """ Record the outcome of a sequence executed on the robot

     Stores a trial: a sequence executed as a whole, whether the robot fell and, if it
    did, when. Trials of the real robot are uploaded here (`source: uploaded`);
    `sequence` simulation jobs store theirs themselves (`source: simulated`).

    `sequence` must name 1 or more existing primitives of the robot (otherwise 422, not
    404). `fall_time_s` may only be given when `fell` is true, and must be at least 0.
    The body angles are optional: give both `angle_x` and `angle_y` or neither. They
    must have equal lengths of 1 to 1000000 finite samples, in radians, and are stored
    at the robot's `sample_rate_hz`. The answer is the trial without its angles.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (NewTrial): The outcome of one execution of a whole sequence.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | Trial]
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
    body: NewTrial,
    idempotency_key: str | Unset = UNSET,

) -> Problem | Trial | None:
    """ Record the outcome of a sequence executed on the robot

     Stores a trial: a sequence executed as a whole, whether the robot fell and, if it
    did, when. Trials of the real robot are uploaded here (`source: uploaded`);
    `sequence` simulation jobs store theirs themselves (`source: simulated`).

    `sequence` must name 1 or more existing primitives of the robot (otherwise 422, not
    404). `fall_time_s` may only be given when `fell` is true, and must be at least 0.
    The body angles are optional: give both `angle_x` and `angle_y` or neither. They
    must have equal lengths of 1 to 1000000 finite samples, in radians, and are stored
    at the robot's `sample_rate_hz`. The answer is the trial without its angles.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (NewTrial): The outcome of one execution of a whole sequence.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | Trial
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
    body: NewTrial,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | Trial]:
    """ Record the outcome of a sequence executed on the robot

     Stores a trial: a sequence executed as a whole, whether the robot fell and, if it
    did, when. Trials of the real robot are uploaded here (`source: uploaded`);
    `sequence` simulation jobs store theirs themselves (`source: simulated`).

    `sequence` must name 1 or more existing primitives of the robot (otherwise 422, not
    404). `fall_time_s` may only be given when `fell` is true, and must be at least 0.
    The body angles are optional: give both `angle_x` and `angle_y` or neither. They
    must have equal lengths of 1 to 1000000 finite samples, in radians, and are stored
    at the robot's `sample_rate_hz`. The answer is the trial without its angles.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (NewTrial): The outcome of one execution of a whole sequence.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | Trial]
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
    body: NewTrial,
    idempotency_key: str | Unset = UNSET,

) -> Problem | Trial | None:
    """ Record the outcome of a sequence executed on the robot

     Stores a trial: a sequence executed as a whole, whether the robot fell and, if it
    did, when. Trials of the real robot are uploaded here (`source: uploaded`);
    `sequence` simulation jobs store theirs themselves (`source: simulated`).

    `sequence` must name 1 or more existing primitives of the robot (otherwise 422, not
    404). `fall_time_s` may only be given when `fell` is true, and must be at least 0.
    The body angles are optional: give both `angle_x` and `angle_y` or neither. They
    must have equal lengths of 1 to 1000000 finite samples, in radians, and are stored
    at the robot's `sample_rate_hz`. The answer is the trial without its angles.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (NewTrial): The outcome of one execution of a whole sequence.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | Trial
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
body=body,
idempotency_key=idempotency_key,

    )).parsed
