from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.job_page import JobPage
from ...models.job_status import JobStatus
from ...models.problem import Problem
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    status: JobStatus | Unset = UNSET,
    first_job: int | Unset = UNSET,
    last_job: int | Unset = UNSET,
    limit: int | Unset = 100,
    cursor: str | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    json_status: str | Unset = UNSET
    if not isinstance(status, Unset):
        json_status = status.value

    params["status"] = json_status

    params["first_job"] = first_job

    params["last_job"] = last_job

    params["limit"] = limit

    params["cursor"] = cursor


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/robots/{robot}/jobs".format(robot=quote(str(robot), safe=""),),
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> JobPage | Problem | None:
    if response.status_code == 200:
        response_200 = JobPage.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[JobPage | Problem]:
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
    status: JobStatus | Unset = UNSET,
    first_job: int | Unset = UNSET,
    last_job: int | Unset = UNSET,
    limit: int | Unset = 100,
    cursor: str | Unset = UNSET,

) -> Response[JobPage | Problem]:
    """ List a robot's simulation jobs

     Lists the robot's jobs, in creation order (the order they run in), with the overall
    `progress` of every job the filters match (not only this page's). The filters
    combine with AND: `status`, and the id range `first_job`..`last_job` (inclusive),
    which a simulation request's `jobs_url` gives, so that a fill's overall progress is
    one GET. An unknown `status` is 400.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        status (JobStatus | Unset): A job's life: `queued` → `running` → `succeeded` or `failed`.
            A queued or running
            job can become `cancelled`. A running job interrupted by a shutdown or crash goes
            back to `queued`.
        first_job (int | Unset):
        last_job (int | Unset):
        limit (int | Unset):  Default: 100.
        cursor (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobPage | Problem]
     """


    kwargs = _get_kwargs(
        robot=robot,
status=status,
first_job=first_job,
last_job=last_job,
limit=limit,
cursor=cursor,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    robot: str,
    *,
    client: AuthenticatedClient,
    status: JobStatus | Unset = UNSET,
    first_job: int | Unset = UNSET,
    last_job: int | Unset = UNSET,
    limit: int | Unset = 100,
    cursor: str | Unset = UNSET,

) -> JobPage | Problem | None:
    """ List a robot's simulation jobs

     Lists the robot's jobs, in creation order (the order they run in), with the overall
    `progress` of every job the filters match (not only this page's). The filters
    combine with AND: `status`, and the id range `first_job`..`last_job` (inclusive),
    which a simulation request's `jobs_url` gives, so that a fill's overall progress is
    one GET. An unknown `status` is 400.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        status (JobStatus | Unset): A job's life: `queued` → `running` → `succeeded` or `failed`.
            A queued or running
            job can become `cancelled`. A running job interrupted by a shutdown or crash goes
            back to `queued`.
        first_job (int | Unset):
        last_job (int | Unset):
        limit (int | Unset):  Default: 100.
        cursor (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobPage | Problem
     """


    return sync_detailed(
        robot=robot,
client=client,
status=status,
first_job=first_job,
last_job=last_job,
limit=limit,
cursor=cursor,

    ).parsed

async def asyncio_detailed(
    robot: str,
    *,
    client: AuthenticatedClient,
    status: JobStatus | Unset = UNSET,
    first_job: int | Unset = UNSET,
    last_job: int | Unset = UNSET,
    limit: int | Unset = 100,
    cursor: str | Unset = UNSET,

) -> Response[JobPage | Problem]:
    """ List a robot's simulation jobs

     Lists the robot's jobs, in creation order (the order they run in), with the overall
    `progress` of every job the filters match (not only this page's). The filters
    combine with AND: `status`, and the id range `first_job`..`last_job` (inclusive),
    which a simulation request's `jobs_url` gives, so that a fill's overall progress is
    one GET. An unknown `status` is 400.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        status (JobStatus | Unset): A job's life: `queued` → `running` → `succeeded` or `failed`.
            A queued or running
            job can become `cancelled`. A running job interrupted by a shutdown or crash goes
            back to `queued`.
        first_job (int | Unset):
        last_job (int | Unset):
        limit (int | Unset):  Default: 100.
        cursor (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobPage | Problem]
     """


    kwargs = _get_kwargs(
        robot=robot,
status=status,
first_job=first_job,
last_job=last_job,
limit=limit,
cursor=cursor,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    robot: str,
    *,
    client: AuthenticatedClient,
    status: JobStatus | Unset = UNSET,
    first_job: int | Unset = UNSET,
    last_job: int | Unset = UNSET,
    limit: int | Unset = 100,
    cursor: str | Unset = UNSET,

) -> JobPage | Problem | None:
    """ List a robot's simulation jobs

     Lists the robot's jobs, in creation order (the order they run in), with the overall
    `progress` of every job the filters match (not only this page's). The filters
    combine with AND: `status`, and the id range `first_job`..`last_job` (inclusive),
    which a simulation request's `jobs_url` gives, so that a fill's overall progress is
    one GET. An unknown `status` is 400.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        status (JobStatus | Unset): A job's life: `queued` → `running` → `succeeded` or `failed`.
            A queued or running
            job can become `cancelled`. A running job interrupted by a shutdown or crash goes
            back to `queued`.
        first_job (int | Unset):
        last_job (int | Unset):
        limit (int | Unset):  Default: 100.
        cursor (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobPage | Problem
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
status=status,
first_job=first_job,
last_job=last_job,
limit=limit,
cursor=cursor,

    )).parsed
