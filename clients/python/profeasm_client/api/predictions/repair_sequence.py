from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.problem import Problem
from ...models.repair_request import RepairRequest
from ...models.repair_response import RepairResponse
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    body: RepairRequest,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/repairs".format(robot=quote(str(robot), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | RepairResponse | None:
    if response.status_code == 200:
        response_200 = RepairResponse.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Problem | RepairResponse]:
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
    body: RepairRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | RepairResponse]:
    """ Other sequences of a sequence's task that are predicted to stand, safest first

     Answers up to `k` other sequences that express the same task as `sequence` and are
    predicted to stand (Algorithm 1), lowest `p_fall` first, then lowest peak |angle|, then
    the robot's primitive order. The task is the sequence's labels, one primitive per
    label: each primitive's only label, or the one `labels` names per position. `fixed`
    keeps the labels' order; `any` (the default) may permute them, never with two
    primitives of one label side by side (as `generate` defines the candidates).

    **Exact.** The search of `/searches` ranks by the ensemble's `p_fall` (calibrated on
    the robot's trials when it has some, as a prediction's is): a standing prefix's
    probability never decreases when it is extended, so the best-first search over
    prefixes meets the answer in order without listing the candidates.

    **Budget.** At most `max_prefixes` prefixes (default 100000, at most 400000; each keeps
    every lane of the ensemble on every watched axis, 64 bytes a lane and axis: about
    0.7 KB with ten members on one axis). The search keeps at most 4,400,000 such states
    (about 280 MB): a budget beyond that for a large ensemble is lowered to it.
    `exhausted` says whether the search finished.

    **Nothing to offer** is a 200 with an empty `repairs` and a `reason`: no other
    candidate stands, or the candidates need recordings the robot lacks (`missing` lists
    them; the search does not run).

    Unknown primitives, labels a primitive does not carry, a sequence whose primitives
    carry several labels without `labels`, a label twice, `k` outside 1–100 and unknown
    fields are 422 `invalid-input`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (RepairRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | RepairResponse]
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
    body: RepairRequest,
    idempotency_key: str | Unset = UNSET,

) -> Problem | RepairResponse | None:
    """ Other sequences of a sequence's task that are predicted to stand, safest first

     Answers up to `k` other sequences that express the same task as `sequence` and are
    predicted to stand (Algorithm 1), lowest `p_fall` first, then lowest peak |angle|, then
    the robot's primitive order. The task is the sequence's labels, one primitive per
    label: each primitive's only label, or the one `labels` names per position. `fixed`
    keeps the labels' order; `any` (the default) may permute them, never with two
    primitives of one label side by side (as `generate` defines the candidates).

    **Exact.** The search of `/searches` ranks by the ensemble's `p_fall` (calibrated on
    the robot's trials when it has some, as a prediction's is): a standing prefix's
    probability never decreases when it is extended, so the best-first search over
    prefixes meets the answer in order without listing the candidates.

    **Budget.** At most `max_prefixes` prefixes (default 100000, at most 400000; each keeps
    every lane of the ensemble on every watched axis, 64 bytes a lane and axis: about
    0.7 KB with ten members on one axis). The search keeps at most 4,400,000 such states
    (about 280 MB): a budget beyond that for a large ensemble is lowered to it.
    `exhausted` says whether the search finished.

    **Nothing to offer** is a 200 with an empty `repairs` and a `reason`: no other
    candidate stands, or the candidates need recordings the robot lacks (`missing` lists
    them; the search does not run).

    Unknown primitives, labels a primitive does not carry, a sequence whose primitives
    carry several labels without `labels`, a label twice, `k` outside 1–100 and unknown
    fields are 422 `invalid-input`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (RepairRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | RepairResponse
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
    body: RepairRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | RepairResponse]:
    """ Other sequences of a sequence's task that are predicted to stand, safest first

     Answers up to `k` other sequences that express the same task as `sequence` and are
    predicted to stand (Algorithm 1), lowest `p_fall` first, then lowest peak |angle|, then
    the robot's primitive order. The task is the sequence's labels, one primitive per
    label: each primitive's only label, or the one `labels` names per position. `fixed`
    keeps the labels' order; `any` (the default) may permute them, never with two
    primitives of one label side by side (as `generate` defines the candidates).

    **Exact.** The search of `/searches` ranks by the ensemble's `p_fall` (calibrated on
    the robot's trials when it has some, as a prediction's is): a standing prefix's
    probability never decreases when it is extended, so the best-first search over
    prefixes meets the answer in order without listing the candidates.

    **Budget.** At most `max_prefixes` prefixes (default 100000, at most 400000; each keeps
    every lane of the ensemble on every watched axis, 64 bytes a lane and axis: about
    0.7 KB with ten members on one axis). The search keeps at most 4,400,000 such states
    (about 280 MB): a budget beyond that for a large ensemble is lowered to it.
    `exhausted` says whether the search finished.

    **Nothing to offer** is a 200 with an empty `repairs` and a `reason`: no other
    candidate stands, or the candidates need recordings the robot lacks (`missing` lists
    them; the search does not run).

    Unknown primitives, labels a primitive does not carry, a sequence whose primitives
    carry several labels without `labels`, a label twice, `k` outside 1–100 and unknown
    fields are 422 `invalid-input`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (RepairRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | RepairResponse]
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
    body: RepairRequest,
    idempotency_key: str | Unset = UNSET,

) -> Problem | RepairResponse | None:
    """ Other sequences of a sequence's task that are predicted to stand, safest first

     Answers up to `k` other sequences that express the same task as `sequence` and are
    predicted to stand (Algorithm 1), lowest `p_fall` first, then lowest peak |angle|, then
    the robot's primitive order. The task is the sequence's labels, one primitive per
    label: each primitive's only label, or the one `labels` names per position. `fixed`
    keeps the labels' order; `any` (the default) may permute them, never with two
    primitives of one label side by side (as `generate` defines the candidates).

    **Exact.** The search of `/searches` ranks by the ensemble's `p_fall` (calibrated on
    the robot's trials when it has some, as a prediction's is): a standing prefix's
    probability never decreases when it is extended, so the best-first search over
    prefixes meets the answer in order without listing the candidates.

    **Budget.** At most `max_prefixes` prefixes (default 100000, at most 400000; each keeps
    every lane of the ensemble on every watched axis, 64 bytes a lane and axis: about
    0.7 KB with ten members on one axis). The search keeps at most 4,400,000 such states
    (about 280 MB): a budget beyond that for a large ensemble is lowered to it.
    `exhausted` says whether the search finished.

    **Nothing to offer** is a 200 with an empty `repairs` and a `reason`: no other
    candidate stands, or the candidates need recordings the robot lacks (`missing` lists
    them; the search does not run).

    Unknown primitives, labels a primitive does not carry, a sequence whose primitives
    carry several labels without `labels`, a label twice, `k` outside 1–100 and unknown
    fields are 422 `invalid-input`.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (RepairRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | RepairResponse
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
body=body,
idempotency_key=idempotency_key,

    )).parsed
