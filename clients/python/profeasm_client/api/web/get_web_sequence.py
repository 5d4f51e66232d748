from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.problem import Problem
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    sequence: str | Unset = UNSET,
    inertial_multiplier: str | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    params["sequence"] = sequence

    params["inertial_multiplier"] = inertial_multiplier


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/robots/{robot}/sequence".format(robot=quote(str(robot), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | Problem | str | None:
    if response.status_code == 200:
        response_200 = response.text
        return response_200

    if response.status_code == 303:
        response_303 = cast(Any, None)
        return response_303

    if response.status_code == 400:
        response_400 = response.text
        return response_400

    if response.status_code == 404:
        response_404 = response.text
        return response_404

    if response.status_code == 414:
        response_414 = Problem.from_dict(response.json())



        return response_414

    if response.status_code == 422:
        response_422 = response.text
        return response_422

    if response.status_code == 431:
        response_431 = Problem.from_dict(response.json())



        return response_431

    if response.status_code == 500:
        response_500 = response.text
        return response_500

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Any | Problem | str]:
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
    sequence: str | Unset = UNSET,
    inertial_multiplier: str | Unset = UNSET,

) -> Response[Any | Problem | str]:
    """ Predict one sequence in a browser

     The prediction of one sequence (as `POST /v1/robots/{robot}/predictions` with the
    paper's parameters, `inertial_multiplier` if given, and missing recordings refused)
    with its Fig. 2 (`GET /v1/robots/{robot}/predictions/plot.svg`, the first unsafe
    segment marked): `p_fall` coloured from green to red, `unsure`, whether it is
    calibrated, where and when it falls, and for a falling sequence its repairs (as
    `POST /v1/robots/{robot}/repairs` answers them), each linking to its own prediction.
    Without `sequence`, the form alone. What the prediction refuses (unknown primitives, missing
    recordings,
    a multiplier out of range) is shown on the page, with the status the API gives it.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        sequence (str | Unset):
        inertial_multiplier (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem | str]
     """


    kwargs = _get_kwargs(
        robot=robot,
sequence=sequence,
inertial_multiplier=inertial_multiplier,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    robot: str,
    *,
    client: AuthenticatedClient,
    sequence: str | Unset = UNSET,
    inertial_multiplier: str | Unset = UNSET,

) -> Any | Problem | str | None:
    """ Predict one sequence in a browser

     The prediction of one sequence (as `POST /v1/robots/{robot}/predictions` with the
    paper's parameters, `inertial_multiplier` if given, and missing recordings refused)
    with its Fig. 2 (`GET /v1/robots/{robot}/predictions/plot.svg`, the first unsafe
    segment marked): `p_fall` coloured from green to red, `unsure`, whether it is
    calibrated, where and when it falls, and for a falling sequence its repairs (as
    `POST /v1/robots/{robot}/repairs` answers them), each linking to its own prediction.
    Without `sequence`, the form alone. What the prediction refuses (unknown primitives, missing
    recordings,
    a multiplier out of range) is shown on the page, with the status the API gives it.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        sequence (str | Unset):
        inertial_multiplier (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem | str
     """


    return sync_detailed(
        robot=robot,
client=client,
sequence=sequence,
inertial_multiplier=inertial_multiplier,

    ).parsed

async def asyncio_detailed(
    robot: str,
    *,
    client: AuthenticatedClient,
    sequence: str | Unset = UNSET,
    inertial_multiplier: str | Unset = UNSET,

) -> Response[Any | Problem | str]:
    """ Predict one sequence in a browser

     The prediction of one sequence (as `POST /v1/robots/{robot}/predictions` with the
    paper's parameters, `inertial_multiplier` if given, and missing recordings refused)
    with its Fig. 2 (`GET /v1/robots/{robot}/predictions/plot.svg`, the first unsafe
    segment marked): `p_fall` coloured from green to red, `unsure`, whether it is
    calibrated, where and when it falls, and for a falling sequence its repairs (as
    `POST /v1/robots/{robot}/repairs` answers them), each linking to its own prediction.
    Without `sequence`, the form alone. What the prediction refuses (unknown primitives, missing
    recordings,
    a multiplier out of range) is shown on the page, with the status the API gives it.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        sequence (str | Unset):
        inertial_multiplier (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem | str]
     """


    kwargs = _get_kwargs(
        robot=robot,
sequence=sequence,
inertial_multiplier=inertial_multiplier,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    robot: str,
    *,
    client: AuthenticatedClient,
    sequence: str | Unset = UNSET,
    inertial_multiplier: str | Unset = UNSET,

) -> Any | Problem | str | None:
    """ Predict one sequence in a browser

     The prediction of one sequence (as `POST /v1/robots/{robot}/predictions` with the
    paper's parameters, `inertial_multiplier` if given, and missing recordings refused)
    with its Fig. 2 (`GET /v1/robots/{robot}/predictions/plot.svg`, the first unsafe
    segment marked): `p_fall` coloured from green to red, `unsure`, whether it is
    calibrated, where and when it falls, and for a falling sequence its repairs (as
    `POST /v1/robots/{robot}/repairs` answers them), each linking to its own prediction.
    Without `sequence`, the form alone. What the prediction refuses (unknown primitives, missing
    recordings,
    a multiplier out of range) is shown on the page, with the status the API gives it.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        sequence (str | Unset):
        inertial_multiplier (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem | str
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
sequence=sequence,
inertial_multiplier=inertial_multiplier,

    )).parsed
