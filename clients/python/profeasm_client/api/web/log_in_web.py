from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.log_in_web_body import LogInWebBody
from ...models.problem import Problem
from typing import cast



def _get_kwargs(
    *,
    body: LogInWebBody,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/login",
    }

    _kwargs["data"] = body.to_dict()
    headers["Content-Type"] = "application/x-www-form-urlencoded"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Any | Problem | str | None:
    if response.status_code == 303:
        response_303 = cast(Any, None)
        return response_303

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = response.text
        return response_401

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
    *,
    client: AuthenticatedClient | Client,
    body: LogInWebBody,

) -> Response[Any | Problem | str]:
    """ Log the browser in with the token

     The right token gets a session cookie (`profeasm_session`: `HttpOnly`,
    `SameSite=Strict`, no expiry, so it ends with the browser session; it holds the
    token's SHA-256, not the token) and a 303 to `next`. The cookie admits the browser's
    GET and HEAD requests only, to the pages and `/v1` alike, so that the page can load
    its figures and job stream; anything that changes data still needs the bearer token.
    A wrong token gets the form again with 401.

    Args:
        body (LogInWebBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem | str]
     """


    kwargs = _get_kwargs(
        body=body,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient | Client,
    body: LogInWebBody,

) -> Any | Problem | str | None:
    """ Log the browser in with the token

     The right token gets a session cookie (`profeasm_session`: `HttpOnly`,
    `SameSite=Strict`, no expiry, so it ends with the browser session; it holds the
    token's SHA-256, not the token) and a 303 to `next`. The cookie admits the browser's
    GET and HEAD requests only, to the pages and `/v1` alike, so that the page can load
    its figures and job stream; anything that changes data still needs the bearer token.
    A wrong token gets the form again with 401.

    Args:
        body (LogInWebBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem | str
     """


    return sync_detailed(
        client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: LogInWebBody,

) -> Response[Any | Problem | str]:
    """ Log the browser in with the token

     The right token gets a session cookie (`profeasm_session`: `HttpOnly`,
    `SameSite=Strict`, no expiry, so it ends with the browser session; it holds the
    token's SHA-256, not the token) and a 303 to `next`. The cookie admits the browser's
    GET and HEAD requests only, to the pages and `/v1` alike, so that the page can load
    its figures and job stream; anything that changes data still needs the bearer token.
    A wrong token gets the form again with 401.

    Args:
        body (LogInWebBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem | str]
     """


    kwargs = _get_kwargs(
        body=body,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: LogInWebBody,

) -> Any | Problem | str | None:
    """ Log the browser in with the token

     The right token gets a session cookie (`profeasm_session`: `HttpOnly`,
    `SameSite=Strict`, no expiry, so it ends with the browser session; it holds the
    token's SHA-256, not the token) and a 303 to `next`. The cookie admits the browser's
    GET and HEAD requests only, to the pages and `/v1` alike, so that the page can load
    its figures and job stream; anything that changes data still needs the bearer token.
    A wrong token gets the form again with 401.

    Args:
        body (LogInWebBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem | str
     """


    return (await asyncio_detailed(
        client=client,
body=body,

    )).parsed
