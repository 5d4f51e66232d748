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
    
) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/metrics",
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | str | None:
    if response.status_code == 200:
        response_200 = response.text
        return response_200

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
    *,
    client: AuthenticatedClient | Client,

) -> Response[Problem | str]:
    """ Get the service's metrics for Prometheus

     The OpenMetrics 1.0 text format (`application/openmetrics-text; version=1.0.0`,
    which Prometheus scrapes; the last line is `# EOF`), written by the
    `prometheus-client` crate. It needs no token, and it names route templates, never
    concrete paths or bodies. Series: `profeasm_http_requests_total{route,method,status}`
    (counter), `profeasm_http_request_duration_seconds{route,method}` (histogram, from
    the request to the response head, buckets from 1 ms to 10 s),
    `profeasm_predicted_sequences_total` and `profeasm_prediction_batches_total`
    (counters), `profeasm_simulation_real_time_factor` (histogram of simulated seconds
    per wall second over each simulation iteration this process's workers finished,
    buckets from 0.25 to 512), `profeasm_job_duration_seconds{kind,outcome}` (histogram
    of the time from this process's claim of a simulation job to its end as succeeded,
    failed or cancelled, buckets from 0.1 s to 1 h), and, read from the database at each
    scrape, `profeasm_jobs{status}` (gauge: the simulation jobs in the database, every
    status; `status="queued"` is the queue's depth) and
    `profeasm_jobs_oldest_queued_age_seconds` (gauge: since the oldest queued job was
    created, 0 when none is queued), then the library cache's
    `profeasm_library_cache_keys_total{source}` (counter; `cache` or `database`),
    `profeasm_library_cache_bytes` and `profeasm_library_cache_robots` (gauges).
    Requests that match no route share the route label `unmatched`. Counters and
    histograms start at zero when the process starts.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | str]
     """


    kwargs = _get_kwargs(
        
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient | Client,

) -> Problem | str | None:
    """ Get the service's metrics for Prometheus

     The OpenMetrics 1.0 text format (`application/openmetrics-text; version=1.0.0`,
    which Prometheus scrapes; the last line is `# EOF`), written by the
    `prometheus-client` crate. It needs no token, and it names route templates, never
    concrete paths or bodies. Series: `profeasm_http_requests_total{route,method,status}`
    (counter), `profeasm_http_request_duration_seconds{route,method}` (histogram, from
    the request to the response head, buckets from 1 ms to 10 s),
    `profeasm_predicted_sequences_total` and `profeasm_prediction_batches_total`
    (counters), `profeasm_simulation_real_time_factor` (histogram of simulated seconds
    per wall second over each simulation iteration this process's workers finished,
    buckets from 0.25 to 512), `profeasm_job_duration_seconds{kind,outcome}` (histogram
    of the time from this process's claim of a simulation job to its end as succeeded,
    failed or cancelled, buckets from 0.1 s to 1 h), and, read from the database at each
    scrape, `profeasm_jobs{status}` (gauge: the simulation jobs in the database, every
    status; `status="queued"` is the queue's depth) and
    `profeasm_jobs_oldest_queued_age_seconds` (gauge: since the oldest queued job was
    created, 0 when none is queued), then the library cache's
    `profeasm_library_cache_keys_total{source}` (counter; `cache` or `database`),
    `profeasm_library_cache_bytes` and `profeasm_library_cache_robots` (gauges).
    Requests that match no route share the route label `unmatched`. Counters and
    histograms start at zero when the process starts.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | str
     """


    return sync_detailed(
        client=client,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,

) -> Response[Problem | str]:
    """ Get the service's metrics for Prometheus

     The OpenMetrics 1.0 text format (`application/openmetrics-text; version=1.0.0`,
    which Prometheus scrapes; the last line is `# EOF`), written by the
    `prometheus-client` crate. It needs no token, and it names route templates, never
    concrete paths or bodies. Series: `profeasm_http_requests_total{route,method,status}`
    (counter), `profeasm_http_request_duration_seconds{route,method}` (histogram, from
    the request to the response head, buckets from 1 ms to 10 s),
    `profeasm_predicted_sequences_total` and `profeasm_prediction_batches_total`
    (counters), `profeasm_simulation_real_time_factor` (histogram of simulated seconds
    per wall second over each simulation iteration this process's workers finished,
    buckets from 0.25 to 512), `profeasm_job_duration_seconds{kind,outcome}` (histogram
    of the time from this process's claim of a simulation job to its end as succeeded,
    failed or cancelled, buckets from 0.1 s to 1 h), and, read from the database at each
    scrape, `profeasm_jobs{status}` (gauge: the simulation jobs in the database, every
    status; `status="queued"` is the queue's depth) and
    `profeasm_jobs_oldest_queued_age_seconds` (gauge: since the oldest queued job was
    created, 0 when none is queued), then the library cache's
    `profeasm_library_cache_keys_total{source}` (counter; `cache` or `database`),
    `profeasm_library_cache_bytes` and `profeasm_library_cache_robots` (gauges).
    Requests that match no route share the route label `unmatched`. Counters and
    histograms start at zero when the process starts.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | str]
     """


    kwargs = _get_kwargs(
        
    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient | Client,

) -> Problem | str | None:
    """ Get the service's metrics for Prometheus

     The OpenMetrics 1.0 text format (`application/openmetrics-text; version=1.0.0`,
    which Prometheus scrapes; the last line is `# EOF`), written by the
    `prometheus-client` crate. It needs no token, and it names route templates, never
    concrete paths or bodies. Series: `profeasm_http_requests_total{route,method,status}`
    (counter), `profeasm_http_request_duration_seconds{route,method}` (histogram, from
    the request to the response head, buckets from 1 ms to 10 s),
    `profeasm_predicted_sequences_total` and `profeasm_prediction_batches_total`
    (counters), `profeasm_simulation_real_time_factor` (histogram of simulated seconds
    per wall second over each simulation iteration this process's workers finished,
    buckets from 0.25 to 512), `profeasm_job_duration_seconds{kind,outcome}` (histogram
    of the time from this process's claim of a simulation job to its end as succeeded,
    failed or cancelled, buckets from 0.1 s to 1 h), and, read from the database at each
    scrape, `profeasm_jobs{status}` (gauge: the simulation jobs in the database, every
    status; `status="queued"` is the queue's depth) and
    `profeasm_jobs_oldest_queued_age_seconds` (gauge: since the oldest queued job was
    created, 0 when none is queued), then the library cache's
    `profeasm_library_cache_keys_total{source}` (counter; `cache` or `database`),
    `profeasm_library_cache_bytes` and `profeasm_library_cache_robots` (gauges).
    Requests that match no route share the route label `unmatched`. Counters and
    histograms start at zero when the process starts.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | str
     """


    return (await asyncio_detailed(
        client=client,

    )).parsed
