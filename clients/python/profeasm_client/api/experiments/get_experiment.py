from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.experiment import Experiment
from ...models.problem import Problem
from typing import cast



def _get_kwargs(
    robot: str,
    id: int,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/robots/{robot}/experiments/{id}".format(robot=quote(str(robot), safe=""),id=quote(str(id), safe=""),),
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Experiment | Problem | None:
    if response.status_code == 200:
        response_200 = Experiment.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Experiment | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    robot: str,
    id: int,
    *,
    client: AuthenticatedClient,

) -> Response[Experiment | Problem]:
    """ Get an experiment, its progress and its report

     Gets one experiment of the robot: its `status`, the `stage` it is at (or ended at)
    with that stage's `progress`, updated as its jobs store iterations, and once it has
    succeeded its `report`. `error` says why a failed one failed.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Experiment | Problem]
     """


    kwargs = _get_kwargs(
        robot=robot,
id=id,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    robot: str,
    id: int,
    *,
    client: AuthenticatedClient,

) -> Experiment | Problem | None:
    """ Get an experiment, its progress and its report

     Gets one experiment of the robot: its `status`, the `stage` it is at (or ended at)
    with that stage's `progress`, updated as its jobs store iterations, and once it has
    succeeded its `report`. `error` says why a failed one failed.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Experiment | Problem
     """


    return sync_detailed(
        robot=robot,
id=id,
client=client,

    ).parsed

async def asyncio_detailed(
    robot: str,
    id: int,
    *,
    client: AuthenticatedClient,

) -> Response[Experiment | Problem]:
    """ Get an experiment, its progress and its report

     Gets one experiment of the robot: its `status`, the `stage` it is at (or ended at)
    with that stage's `progress`, updated as its jobs store iterations, and once it has
    succeeded its `report`. `error` says why a failed one failed.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Experiment | Problem]
     """


    kwargs = _get_kwargs(
        robot=robot,
id=id,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    robot: str,
    id: int,
    *,
    client: AuthenticatedClient,

) -> Experiment | Problem | None:
    """ Get an experiment, its progress and its report

     Gets one experiment of the robot: its `status`, the `stage` it is at (or ended at)
    with that stage's `progress`, updated as its jobs store iterations, and once it has
    succeeded its `report`. `error` says why a failed one failed.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Experiment | Problem
     """


    return (await asyncio_detailed(
        robot=robot,
id=id,
client=client,

    )).parsed
