from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.problem import Problem
from typing import cast



def _get_kwargs(
    robot: str,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/robots/{robot}/jobs/events".format(robot=quote(str(robot), safe=""),),
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | str | None:
    if response.status_code == 200:
        response_200 = response.text
        return response_200

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())



        return response_401

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())



        return response_404

    if response.status_code == 414:
        response_414 = Problem.from_dict(response.json())



        return response_414

    if response.status_code == 431:
        response_431 = Problem.from_dict(response.json())



        return response_431

    if response.status_code == 500:
        response_500 = Problem.from_dict(response.json())



        return response_500

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Problem | str]:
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

) -> Response[Problem | str]:
    """ Follow a robot's jobs as server-sent events

     A `text/event-stream` (for a browser's `EventSource`, or any SSE client) of the
    robot's simulation jobs. It starts with every job that is queued or running, then
    sends a job each time one is queued, changes status, stores an iteration or fails a
    store attempt, and once more when it ends. Each event is `event: job`, `id:` the
    job's id, and `data:` the Job as JSON. Changes are looked for every 0.5 s, so a job
    that changes several times in between is sent once, as it is then. Comments keep the
    connection alive every 15 s. The stream ends after 15 minutes (EventSource
    reconnects by itself), when the robot is deleted, or after `event: error` when the
    jobs cannot be read.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | str]
     """


    kwargs = _get_kwargs(
        robot=robot,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    robot: str,
    *,
    client: AuthenticatedClient,

) -> Problem | str | None:
    """ Follow a robot's jobs as server-sent events

     A `text/event-stream` (for a browser's `EventSource`, or any SSE client) of the
    robot's simulation jobs. It starts with every job that is queued or running, then
    sends a job each time one is queued, changes status, stores an iteration or fails a
    store attempt, and once more when it ends. Each event is `event: job`, `id:` the
    job's id, and `data:` the Job as JSON. Changes are looked for every 0.5 s, so a job
    that changes several times in between is sent once, as it is then. Comments keep the
    connection alive every 15 s. The stream ends after 15 minutes (EventSource
    reconnects by itself), when the robot is deleted, or after `event: error` when the
    jobs cannot be read.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | str
     """


    return sync_detailed(
        robot=robot,
client=client,

    ).parsed

async def asyncio_detailed(
    robot: str,
    *,
    client: AuthenticatedClient,

) -> Response[Problem | str]:
    """ Follow a robot's jobs as server-sent events

     A `text/event-stream` (for a browser's `EventSource`, or any SSE client) of the
    robot's simulation jobs. It starts with every job that is queued or running, then
    sends a job each time one is queued, changes status, stores an iteration or fails a
    store attempt, and once more when it ends. Each event is `event: job`, `id:` the
    job's id, and `data:` the Job as JSON. Changes are looked for every 0.5 s, so a job
    that changes several times in between is sent once, as it is then. Comments keep the
    connection alive every 15 s. The stream ends after 15 minutes (EventSource
    reconnects by itself), when the robot is deleted, or after `event: error` when the
    jobs cannot be read.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | str]
     """


    kwargs = _get_kwargs(
        robot=robot,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    robot: str,
    *,
    client: AuthenticatedClient,

) -> Problem | str | None:
    """ Follow a robot's jobs as server-sent events

     A `text/event-stream` (for a browser's `EventSource`, or any SSE client) of the
    robot's simulation jobs. It starts with every job that is queued or running, then
    sends a job each time one is queued, changes status, stores an iteration or fails a
    store attempt, and once more when it ends. Each event is `event: job`, `id:` the
    job's id, and `data:` the Job as JSON. Changes are looked for every 0.5 s, so a job
    that changes several times in between is sent once, as it is then. Comments keep the
    connection alive every 15 s. The stream ends after 15 minutes (EventSource
    reconnects by itself), when the robot is deleted, or after `event: error` when the
    jobs cannot be read.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | str
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,

    )).parsed
