from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.job import Job
from ...models.problem import Problem
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    id: int,
    *,
    wait: float | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    params["wait"] = wait


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs/{id}".format(id=quote(str(id), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Job | Problem | None:
    if response.status_code == 200:
        response_200 = Job.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Job | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    id: int,
    *,
    client: AuthenticatedClient,
    wait: float | Unset = UNSET,

) -> Response[Job | Problem]:
    """ Get a simulation job and its progress

     Gets a job by its id (job ids are unique across robots). `completed` and
    `progress` grow as iterations are stored; `status` says whether it is queued,
    running or has ended.

    With `wait`, the answer comes as soon as the job changes (its status, `completed`,
    or a failed store attempt), or once `wait` seconds have passed with the job as it
    is then, or at once for a job that has ended: a long-poll, so a client follows a
    job by asking again with `wait` until its status is final, without polling. The
    wait is cut to a second below the server's request timeout.

    Args:
        id (int):
        wait (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Job | Problem]
     """


    kwargs = _get_kwargs(
        id=id,
wait=wait,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    id: int,
    *,
    client: AuthenticatedClient,
    wait: float | Unset = UNSET,

) -> Job | Problem | None:
    """ Get a simulation job and its progress

     Gets a job by its id (job ids are unique across robots). `completed` and
    `progress` grow as iterations are stored; `status` says whether it is queued,
    running or has ended.

    With `wait`, the answer comes as soon as the job changes (its status, `completed`,
    or a failed store attempt), or once `wait` seconds have passed with the job as it
    is then, or at once for a job that has ended: a long-poll, so a client follows a
    job by asking again with `wait` until its status is final, without polling. The
    wait is cut to a second below the server's request timeout.

    Args:
        id (int):
        wait (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Job | Problem
     """


    return sync_detailed(
        id=id,
client=client,
wait=wait,

    ).parsed

async def asyncio_detailed(
    id: int,
    *,
    client: AuthenticatedClient,
    wait: float | Unset = UNSET,

) -> Response[Job | Problem]:
    """ Get a simulation job and its progress

     Gets a job by its id (job ids are unique across robots). `completed` and
    `progress` grow as iterations are stored; `status` says whether it is queued,
    running or has ended.

    With `wait`, the answer comes as soon as the job changes (its status, `completed`,
    or a failed store attempt), or once `wait` seconds have passed with the job as it
    is then, or at once for a job that has ended: a long-poll, so a client follows a
    job by asking again with `wait` until its status is final, without polling. The
    wait is cut to a second below the server's request timeout.

    Args:
        id (int):
        wait (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Job | Problem]
     """


    kwargs = _get_kwargs(
        id=id,
wait=wait,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    id: int,
    *,
    client: AuthenticatedClient,
    wait: float | Unset = UNSET,

) -> Job | Problem | None:
    """ Get a simulation job and its progress

     Gets a job by its id (job ids are unique across robots). `completed` and
    `progress` grow as iterations are stored; `status` says whether it is queued,
    running or has ended.

    With `wait`, the answer comes as soon as the job changes (its status, `completed`,
    or a failed store attempt), or once `wait` seconds have passed with the job as it
    is then, or at once for a job that has ended: a long-poll, so a client follows a
    job by asking again with `wait` until its status is final, without polling. The
    wait is cut to a second below the server's request timeout.

    Args:
        id (int):
        wait (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Job | Problem
     """


    return (await asyncio_detailed(
        id=id,
client=client,
wait=wait,

    )).parsed
