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
    primitive: str,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/robots/{robot}/primitives/{primitive}.motion".format(robot=quote(str(robot), safe=""),primitive=quote(str(primitive), safe=""),),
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

    if response.status_code == 409:
        response_409 = Problem.from_dict(response.json())



        return response_409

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
    primitive: str,
    *,
    client: AuthenticatedClient,

) -> Response[Problem | str]:
    """ Export a primitive as a Webots motion file

     Writes the primitive's keyframes as a Webots `.motion` file: one pose per keyframe at
    the running sum of the durations, rounded to whole milliseconds (a pose that would
    land on the millisecond of the one before is put 1 ms after it). Joints a keyframe
    does not name are `*`. `LHand`/`RHand` are written as the eight `LPhalanx`/`RPhalanx`
    columns of Webots' NAO. Importing the file gives the same keyframes back whenever
    the durations are whole milliseconds, which every imported Webots file has. A
    primitive without keyframes gets 409. The path serves only GET (and HEAD); other
    methods get 405 with `Allow: GET,HEAD`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        primitive (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and
            '-'.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | str]
     """


    kwargs = _get_kwargs(
        robot=robot,
primitive=primitive,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    robot: str,
    primitive: str,
    *,
    client: AuthenticatedClient,

) -> Problem | str | None:
    """ Export a primitive as a Webots motion file

     Writes the primitive's keyframes as a Webots `.motion` file: one pose per keyframe at
    the running sum of the durations, rounded to whole milliseconds (a pose that would
    land on the millisecond of the one before is put 1 ms after it). Joints a keyframe
    does not name are `*`. `LHand`/`RHand` are written as the eight `LPhalanx`/`RPhalanx`
    columns of Webots' NAO. Importing the file gives the same keyframes back whenever
    the durations are whole milliseconds, which every imported Webots file has. A
    primitive without keyframes gets 409. The path serves only GET (and HEAD); other
    methods get 405 with `Allow: GET,HEAD`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        primitive (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and
            '-'.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | str
     """


    return sync_detailed(
        robot=robot,
primitive=primitive,
client=client,

    ).parsed

async def asyncio_detailed(
    robot: str,
    primitive: str,
    *,
    client: AuthenticatedClient,

) -> Response[Problem | str]:
    """ Export a primitive as a Webots motion file

     Writes the primitive's keyframes as a Webots `.motion` file: one pose per keyframe at
    the running sum of the durations, rounded to whole milliseconds (a pose that would
    land on the millisecond of the one before is put 1 ms after it). Joints a keyframe
    does not name are `*`. `LHand`/`RHand` are written as the eight `LPhalanx`/`RPhalanx`
    columns of Webots' NAO. Importing the file gives the same keyframes back whenever
    the durations are whole milliseconds, which every imported Webots file has. A
    primitive without keyframes gets 409. The path serves only GET (and HEAD); other
    methods get 405 with `Allow: GET,HEAD`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        primitive (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and
            '-'.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | str]
     """


    kwargs = _get_kwargs(
        robot=robot,
primitive=primitive,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    robot: str,
    primitive: str,
    *,
    client: AuthenticatedClient,

) -> Problem | str | None:
    """ Export a primitive as a Webots motion file

     Writes the primitive's keyframes as a Webots `.motion` file: one pose per keyframe at
    the running sum of the durations, rounded to whole milliseconds (a pose that would
    land on the millisecond of the one before is put 1 ms after it). Joints a keyframe
    does not name are `*`. `LHand`/`RHand` are written as the eight `LPhalanx`/`RPhalanx`
    columns of Webots' NAO. Importing the file gives the same keyframes back whenever
    the durations are whole milliseconds, which every imported Webots file has. A
    primitive without keyframes gets 409. The path serves only GET (and HEAD); other
    methods get 405 with `Allow: GET,HEAD`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        primitive (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and
            '-'.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | str
     """


    return (await asyncio_detailed(
        robot=robot,
primitive=primitive,
client=client,

    )).parsed
