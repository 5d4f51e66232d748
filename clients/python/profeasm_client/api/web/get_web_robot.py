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
    evaluation: int | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    params["evaluation"] = evaluation


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/robots/{robot}".format(robot=quote(str(robot), safe=""),),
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
    evaluation: int | Unset = UNSET,

) -> Response[Any | Problem | str]:
    """ See one robot in a browser

     One robot at a glance: its library; the coverage matrix of the |P|(|P|+1) recordings
    ProFeaSM needs (the initial pose's row holds each `single_P`, the diagonal each
    `startSingle_P`, row P and column Q `interpolation_{P,Q}`; each cell recorded with its
    iterations, queued, or missing); every unfinished job and the latest 20 others; the
    trials' tally and the latest 20; the latest 20 evaluations and the Fig. 3 curve of one
    (`evaluation`, by default the latest); the latest 20 experiments with their stage,
    progress and findings; and forms to predict a sequence or search. Its script follows
    `GET /v1/robots/{robot}/jobs/events` (and, while an experiment is unfinished, the page
    every 3 s) and swaps in the sections a change touches, fetched again from this page.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        evaluation (int | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem | str]
     """


    kwargs = _get_kwargs(
        robot=robot,
evaluation=evaluation,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    robot: str,
    *,
    client: AuthenticatedClient,
    evaluation: int | Unset = UNSET,

) -> Any | Problem | str | None:
    """ See one robot in a browser

     One robot at a glance: its library; the coverage matrix of the |P|(|P|+1) recordings
    ProFeaSM needs (the initial pose's row holds each `single_P`, the diagonal each
    `startSingle_P`, row P and column Q `interpolation_{P,Q}`; each cell recorded with its
    iterations, queued, or missing); every unfinished job and the latest 20 others; the
    trials' tally and the latest 20; the latest 20 evaluations and the Fig. 3 curve of one
    (`evaluation`, by default the latest); the latest 20 experiments with their stage,
    progress and findings; and forms to predict a sequence or search. Its script follows
    `GET /v1/robots/{robot}/jobs/events` (and, while an experiment is unfinished, the page
    every 3 s) and swaps in the sections a change touches, fetched again from this page.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        evaluation (int | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem | str
     """


    return sync_detailed(
        robot=robot,
client=client,
evaluation=evaluation,

    ).parsed

async def asyncio_detailed(
    robot: str,
    *,
    client: AuthenticatedClient,
    evaluation: int | Unset = UNSET,

) -> Response[Any | Problem | str]:
    """ See one robot in a browser

     One robot at a glance: its library; the coverage matrix of the |P|(|P|+1) recordings
    ProFeaSM needs (the initial pose's row holds each `single_P`, the diagonal each
    `startSingle_P`, row P and column Q `interpolation_{P,Q}`; each cell recorded with its
    iterations, queued, or missing); every unfinished job and the latest 20 others; the
    trials' tally and the latest 20; the latest 20 evaluations and the Fig. 3 curve of one
    (`evaluation`, by default the latest); the latest 20 experiments with their stage,
    progress and findings; and forms to predict a sequence or search. Its script follows
    `GET /v1/robots/{robot}/jobs/events` (and, while an experiment is unfinished, the page
    every 3 s) and swaps in the sections a change touches, fetched again from this page.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        evaluation (int | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem | str]
     """


    kwargs = _get_kwargs(
        robot=robot,
evaluation=evaluation,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    robot: str,
    *,
    client: AuthenticatedClient,
    evaluation: int | Unset = UNSET,

) -> Any | Problem | str | None:
    """ See one robot in a browser

     One robot at a glance: its library; the coverage matrix of the |P|(|P|+1) recordings
    ProFeaSM needs (the initial pose's row holds each `single_P`, the diagonal each
    `startSingle_P`, row P and column Q `interpolation_{P,Q}`; each cell recorded with its
    iterations, queued, or missing); every unfinished job and the latest 20 others; the
    trials' tally and the latest 20; the latest 20 evaluations and the Fig. 3 curve of one
    (`evaluation`, by default the latest); the latest 20 experiments with their stage,
    progress and findings; and forms to predict a sequence or search. Its script follows
    `GET /v1/robots/{robot}/jobs/events` (and, while an experiment is unfinished, the page
    every 3 s) and swaps in the sections a change touches, fetched again from this page.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        evaluation (int | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem | str
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
evaluation=evaluation,

    )).parsed
