from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.problem import Problem
from ...models.search_request import SearchRequest
from ...models.search_response import SearchResponse
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    body: SearchRequest,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/searches".format(robot=quote(str(robot), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | SearchResponse | None:
    if response.status_code == 200:
        response_200 = SearchResponse.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Problem | SearchResponse]:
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
    body: SearchRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | SearchResponse]:
    """ Find the safest sequences that express a task's labels

     Answers the `k` candidates of a task that do not fall, with the lowest peak |angle|,
    best first, without listing the candidates: a task of 8 labels over 25 primitives each
    has 25^8 ≈ 1.5 × 10^11. The candidates are those `generate` of a prediction would list
    for the same `labels` and `order` (one primitive per label, no two neighbours sharing a
    label), without the `exclude_primitives`. Each is predicted as a prediction request
    would predict it, with the same `params`.

    **Exact.** A prefix's peak never decreases when it is extended, and a prefix that
    falls makes all its extensions fall, so a best-first search over prefixes finds the
    exact answer. Ties of peak go by the robot's primitive order (creation order),
    position by position.

    **Budget.** The search predicts at most `max_prefixes` prefixes (default 1000000, at
    most 4000000; about 170 bytes of memory each until the answer). When the budget stops
    it first, `exhausted` is false and `results` holds the best complete candidates met
    so far, best first, possibly fewer than `k`. `explored` says how many prefixes were
    predicted.

    **Recordings.** Every recording some candidate needs must exist (the single of every
    possible first primitive, and the interpolation and start_single of every possible
    step); otherwise the answer is 422 `missing-recordings`, listing all of them.

    Labels no candidate can express, unknown primitive names, `k` outside 1–1000 and
    unknown fields are 422 `invalid-input`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (SearchRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SearchResponse]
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
    body: SearchRequest,
    idempotency_key: str | Unset = UNSET,

) -> Problem | SearchResponse | None:
    """ Find the safest sequences that express a task's labels

     Answers the `k` candidates of a task that do not fall, with the lowest peak |angle|,
    best first, without listing the candidates: a task of 8 labels over 25 primitives each
    has 25^8 ≈ 1.5 × 10^11. The candidates are those `generate` of a prediction would list
    for the same `labels` and `order` (one primitive per label, no two neighbours sharing a
    label), without the `exclude_primitives`. Each is predicted as a prediction request
    would predict it, with the same `params`.

    **Exact.** A prefix's peak never decreases when it is extended, and a prefix that
    falls makes all its extensions fall, so a best-first search over prefixes finds the
    exact answer. Ties of peak go by the robot's primitive order (creation order),
    position by position.

    **Budget.** The search predicts at most `max_prefixes` prefixes (default 1000000, at
    most 4000000; about 170 bytes of memory each until the answer). When the budget stops
    it first, `exhausted` is false and `results` holds the best complete candidates met
    so far, best first, possibly fewer than `k`. `explored` says how many prefixes were
    predicted.

    **Recordings.** Every recording some candidate needs must exist (the single of every
    possible first primitive, and the interpolation and start_single of every possible
    step); otherwise the answer is 422 `missing-recordings`, listing all of them.

    Labels no candidate can express, unknown primitive names, `k` outside 1–1000 and
    unknown fields are 422 `invalid-input`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (SearchRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SearchResponse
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
    body: SearchRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | SearchResponse]:
    """ Find the safest sequences that express a task's labels

     Answers the `k` candidates of a task that do not fall, with the lowest peak |angle|,
    best first, without listing the candidates: a task of 8 labels over 25 primitives each
    has 25^8 ≈ 1.5 × 10^11. The candidates are those `generate` of a prediction would list
    for the same `labels` and `order` (one primitive per label, no two neighbours sharing a
    label), without the `exclude_primitives`. Each is predicted as a prediction request
    would predict it, with the same `params`.

    **Exact.** A prefix's peak never decreases when it is extended, and a prefix that
    falls makes all its extensions fall, so a best-first search over prefixes finds the
    exact answer. Ties of peak go by the robot's primitive order (creation order),
    position by position.

    **Budget.** The search predicts at most `max_prefixes` prefixes (default 1000000, at
    most 4000000; about 170 bytes of memory each until the answer). When the budget stops
    it first, `exhausted` is false and `results` holds the best complete candidates met
    so far, best first, possibly fewer than `k`. `explored` says how many prefixes were
    predicted.

    **Recordings.** Every recording some candidate needs must exist (the single of every
    possible first primitive, and the interpolation and start_single of every possible
    step); otherwise the answer is 422 `missing-recordings`, listing all of them.

    Labels no candidate can express, unknown primitive names, `k` outside 1–1000 and
    unknown fields are 422 `invalid-input`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (SearchRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SearchResponse]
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
    body: SearchRequest,
    idempotency_key: str | Unset = UNSET,

) -> Problem | SearchResponse | None:
    """ Find the safest sequences that express a task's labels

     Answers the `k` candidates of a task that do not fall, with the lowest peak |angle|,
    best first, without listing the candidates: a task of 8 labels over 25 primitives each
    has 25^8 ≈ 1.5 × 10^11. The candidates are those `generate` of a prediction would list
    for the same `labels` and `order` (one primitive per label, no two neighbours sharing a
    label), without the `exclude_primitives`. Each is predicted as a prediction request
    would predict it, with the same `params`.

    **Exact.** A prefix's peak never decreases when it is extended, and a prefix that
    falls makes all its extensions fall, so a best-first search over prefixes finds the
    exact answer. Ties of peak go by the robot's primitive order (creation order),
    position by position.

    **Budget.** The search predicts at most `max_prefixes` prefixes (default 1000000, at
    most 4000000; about 170 bytes of memory each until the answer). When the budget stops
    it first, `exhausted` is false and `results` holds the best complete candidates met
    so far, best first, possibly fewer than `k`. `explored` says how many prefixes were
    predicted.

    **Recordings.** Every recording some candidate needs must exist (the single of every
    possible first primitive, and the interpolation and start_single of every possible
    step); otherwise the answer is 422 `missing-recordings`, listing all of them.

    Labels no candidate can express, unknown primitive names, `k` outside 1–1000 and
    unknown fields are 422 `invalid-input`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (SearchRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SearchResponse
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
body=body,
idempotency_key=idempotency_key,

    )).parsed
