from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.evaluation import Evaluation
from ...models.evaluation_request import EvaluationRequest
from ...models.problem import Problem
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    body: EvaluationRequest,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/evaluations".format(robot=quote(str(robot), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Evaluation | Problem | None:
    if response.status_code == 201:
        response_201 = Evaluation.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Evaluation | Problem]:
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
    body: EvaluationRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[Evaluation | Problem]:
    """ Evaluate the predictions against the robot's trials

     Runs ProFeaSM over the sequences of the robot's trials once for each of
    `inertial_multipliers` and scores the predictions against what happened (the
    paper's Fig. 3). The evaluation is stored, and the answer is 201 with its Location.

    **Truth.** Only trials of `source` count (`simulated`, `uploaded` or `any`, the
    default). Trials are grouped by distinct sequence. A sequence counts as falling when
    more than half of its trials fell (the majority); `sequences` lists each with its
    number of trials (`runs`) and of trials that fell (`runs_fell`). A robot without any
    trial of that source gives 422 `invalid-input` at `/source`.

    **Scores.** A fall is the positive class. For each multiplier, `points` gives the
    confusion counts (`tp`, `fp`, `fn`, `tn`, one per distinct sequence), the precision
    TP / (TP + FP), null when no sequence is predicted to fall, and the recall
    TP / (TP + FN), null when no sequence fell.

    **Recommendation.** `recommended_inertial_multiplier` is the multiplier with the
    highest precision among the points whose recall is at least `target_recall`
    (default 1), the smaller multiplier on a tie (a null precision counts as 0). It is
    null when no point reaches the target recall.

    **Baseline.** `stitch_only` scores ProFeaSM with the multiplier at 0: the step
    multiplier then stays 1, so the prediction is the stitched trajectory itself,
    checked against `fallen_threshold`. It shows what ProFeaSM adds.

    **Input.** `inertial_multipliers` holds 1 to 100 numbers from 0 to 1000 (default
    10, 20, …, 100, the paper's sweep). `params` takes the other prediction parameters
    with the paper's defaults; giving `params.inertial_multiplier` is 422
    `invalid-input` (the sweep goes in `inertial_multipliers`). `target_recall` must be
    above 0 and at most 1. All these violations are reported together. Every recording
    the trials' sequences need must exist, or the answer is 422 `missing-recordings`
    listing all missing keys (nothing is simulated). Unknown fields are errors (422).

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (EvaluationRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Evaluation | Problem]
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
    body: EvaluationRequest,
    idempotency_key: str | Unset = UNSET,

) -> Evaluation | Problem | None:
    """ Evaluate the predictions against the robot's trials

     Runs ProFeaSM over the sequences of the robot's trials once for each of
    `inertial_multipliers` and scores the predictions against what happened (the
    paper's Fig. 3). The evaluation is stored, and the answer is 201 with its Location.

    **Truth.** Only trials of `source` count (`simulated`, `uploaded` or `any`, the
    default). Trials are grouped by distinct sequence. A sequence counts as falling when
    more than half of its trials fell (the majority); `sequences` lists each with its
    number of trials (`runs`) and of trials that fell (`runs_fell`). A robot without any
    trial of that source gives 422 `invalid-input` at `/source`.

    **Scores.** A fall is the positive class. For each multiplier, `points` gives the
    confusion counts (`tp`, `fp`, `fn`, `tn`, one per distinct sequence), the precision
    TP / (TP + FP), null when no sequence is predicted to fall, and the recall
    TP / (TP + FN), null when no sequence fell.

    **Recommendation.** `recommended_inertial_multiplier` is the multiplier with the
    highest precision among the points whose recall is at least `target_recall`
    (default 1), the smaller multiplier on a tie (a null precision counts as 0). It is
    null when no point reaches the target recall.

    **Baseline.** `stitch_only` scores ProFeaSM with the multiplier at 0: the step
    multiplier then stays 1, so the prediction is the stitched trajectory itself,
    checked against `fallen_threshold`. It shows what ProFeaSM adds.

    **Input.** `inertial_multipliers` holds 1 to 100 numbers from 0 to 1000 (default
    10, 20, …, 100, the paper's sweep). `params` takes the other prediction parameters
    with the paper's defaults; giving `params.inertial_multiplier` is 422
    `invalid-input` (the sweep goes in `inertial_multipliers`). `target_recall` must be
    above 0 and at most 1. All these violations are reported together. Every recording
    the trials' sequences need must exist, or the answer is 422 `missing-recordings`
    listing all missing keys (nothing is simulated). Unknown fields are errors (422).

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (EvaluationRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Evaluation | Problem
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
    body: EvaluationRequest,
    idempotency_key: str | Unset = UNSET,

) -> Response[Evaluation | Problem]:
    """ Evaluate the predictions against the robot's trials

     Runs ProFeaSM over the sequences of the robot's trials once for each of
    `inertial_multipliers` and scores the predictions against what happened (the
    paper's Fig. 3). The evaluation is stored, and the answer is 201 with its Location.

    **Truth.** Only trials of `source` count (`simulated`, `uploaded` or `any`, the
    default). Trials are grouped by distinct sequence. A sequence counts as falling when
    more than half of its trials fell (the majority); `sequences` lists each with its
    number of trials (`runs`) and of trials that fell (`runs_fell`). A robot without any
    trial of that source gives 422 `invalid-input` at `/source`.

    **Scores.** A fall is the positive class. For each multiplier, `points` gives the
    confusion counts (`tp`, `fp`, `fn`, `tn`, one per distinct sequence), the precision
    TP / (TP + FP), null when no sequence is predicted to fall, and the recall
    TP / (TP + FN), null when no sequence fell.

    **Recommendation.** `recommended_inertial_multiplier` is the multiplier with the
    highest precision among the points whose recall is at least `target_recall`
    (default 1), the smaller multiplier on a tie (a null precision counts as 0). It is
    null when no point reaches the target recall.

    **Baseline.** `stitch_only` scores ProFeaSM with the multiplier at 0: the step
    multiplier then stays 1, so the prediction is the stitched trajectory itself,
    checked against `fallen_threshold`. It shows what ProFeaSM adds.

    **Input.** `inertial_multipliers` holds 1 to 100 numbers from 0 to 1000 (default
    10, 20, …, 100, the paper's sweep). `params` takes the other prediction parameters
    with the paper's defaults; giving `params.inertial_multiplier` is 422
    `invalid-input` (the sweep goes in `inertial_multipliers`). `target_recall` must be
    above 0 and at most 1. All these violations are reported together. Every recording
    the trials' sequences need must exist, or the answer is 422 `missing-recordings`
    listing all missing keys (nothing is simulated). Unknown fields are errors (422).

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (EvaluationRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Evaluation | Problem]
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
    body: EvaluationRequest,
    idempotency_key: str | Unset = UNSET,

) -> Evaluation | Problem | None:
    """ Evaluate the predictions against the robot's trials

     Runs ProFeaSM over the sequences of the robot's trials once for each of
    `inertial_multipliers` and scores the predictions against what happened (the
    paper's Fig. 3). The evaluation is stored, and the answer is 201 with its Location.

    **Truth.** Only trials of `source` count (`simulated`, `uploaded` or `any`, the
    default). Trials are grouped by distinct sequence. A sequence counts as falling when
    more than half of its trials fell (the majority); `sequences` lists each with its
    number of trials (`runs`) and of trials that fell (`runs_fell`). A robot without any
    trial of that source gives 422 `invalid-input` at `/source`.

    **Scores.** A fall is the positive class. For each multiplier, `points` gives the
    confusion counts (`tp`, `fp`, `fn`, `tn`, one per distinct sequence), the precision
    TP / (TP + FP), null when no sequence is predicted to fall, and the recall
    TP / (TP + FN), null when no sequence fell.

    **Recommendation.** `recommended_inertial_multiplier` is the multiplier with the
    highest precision among the points whose recall is at least `target_recall`
    (default 1), the smaller multiplier on a tie (a null precision counts as 0). It is
    null when no point reaches the target recall.

    **Baseline.** `stitch_only` scores ProFeaSM with the multiplier at 0: the step
    multiplier then stays 1, so the prediction is the stitched trajectory itself,
    checked against `fallen_threshold`. It shows what ProFeaSM adds.

    **Input.** `inertial_multipliers` holds 1 to 100 numbers from 0 to 1000 (default
    10, 20, …, 100, the paper's sweep). `params` takes the other prediction parameters
    with the paper's defaults; giving `params.inertial_multiplier` is 422
    `invalid-input` (the sweep goes in `inertial_multipliers`). `target_recall` must be
    above 0 and at most 1. All these violations are reported together. Every recording
    the trials' sequences need must exist, or the answer is 422 `missing-recordings`
    listing all missing keys (nothing is simulated). Unknown fields are errors (422).

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        idempotency_key (str | Unset):
        body (EvaluationRequest):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Evaluation | Problem
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
body=body,
idempotency_key=idempotency_key,

    )).parsed
