from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.new_robot import NewRobot
from ...models.problem import Problem
from ...models.robot import Robot
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    *,
    body: NewRobot,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | Robot | None:
    if response.status_code == 201:
        response_201 = Robot.from_dict(response.json())



        return response_201

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())



        return response_401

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Problem | Robot]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: NewRobot,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | Robot]:
    """ Register a robot

     Registers a robot under a unique name. Every recording of the robot must be sampled
    at `sample_rate_hz`. The `model` decides which joint table keyframes are checked
    against; `other` has no table, and the simulator cannot simulate it.

    Three optional fields configure the simulation:
    * `initial_pose` (joint name → angle in radians) is the pose every execution starts
      from. Joints it does not name take their StandInit angle; omitted or null means
      StandInit. It is checked like a keyframe's joints: on `nao-h25` and `nao-h21` every
      joint must be known to the model and within its limits (the 422 names the joint
      and the limits, at `/initial_pose/<joint>`), and `LHipYawPitch` and `RHipYawPitch`
      must agree if both are named. On `other`, joint names must follow the name rule.
    * `velocity_fraction` (default 0.7, the paper's value for simulation) is the share
      of each joint's maximum velocity a move may use; it must be above 0 and at most 1.
    * `interpolation` (default `linear`) is how joint targets move between keyframes:
      at constant speed, or with the `minimum_jerk` profile.

    All violations are reported together.

    Args:
        idempotency_key (str | Unset):
        body (NewRobot): The server treats null in `velocity_fraction` and `interpolation` like an
            absent field.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | Robot]
     """


    kwargs = _get_kwargs(
        body=body,
idempotency_key=idempotency_key,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient,
    body: NewRobot,
    idempotency_key: str | Unset = UNSET,

) -> Problem | Robot | None:
    """ Register a robot

     Registers a robot under a unique name. Every recording of the robot must be sampled
    at `sample_rate_hz`. The `model` decides which joint table keyframes are checked
    against; `other` has no table, and the simulator cannot simulate it.

    Three optional fields configure the simulation:
    * `initial_pose` (joint name → angle in radians) is the pose every execution starts
      from. Joints it does not name take their StandInit angle; omitted or null means
      StandInit. It is checked like a keyframe's joints: on `nao-h25` and `nao-h21` every
      joint must be known to the model and within its limits (the 422 names the joint
      and the limits, at `/initial_pose/<joint>`), and `LHipYawPitch` and `RHipYawPitch`
      must agree if both are named. On `other`, joint names must follow the name rule.
    * `velocity_fraction` (default 0.7, the paper's value for simulation) is the share
      of each joint's maximum velocity a move may use; it must be above 0 and at most 1.
    * `interpolation` (default `linear`) is how joint targets move between keyframes:
      at constant speed, or with the `minimum_jerk` profile.

    All violations are reported together.

    Args:
        idempotency_key (str | Unset):
        body (NewRobot): The server treats null in `velocity_fraction` and `interpolation` like an
            absent field.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | Robot
     """


    return sync_detailed(
        client=client,
body=body,
idempotency_key=idempotency_key,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: NewRobot,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | Robot]:
    """ Register a robot

     Registers a robot under a unique name. Every recording of the robot must be sampled
    at `sample_rate_hz`. The `model` decides which joint table keyframes are checked
    against; `other` has no table, and the simulator cannot simulate it.

    Three optional fields configure the simulation:
    * `initial_pose` (joint name → angle in radians) is the pose every execution starts
      from. Joints it does not name take their StandInit angle; omitted or null means
      StandInit. It is checked like a keyframe's joints: on `nao-h25` and `nao-h21` every
      joint must be known to the model and within its limits (the 422 names the joint
      and the limits, at `/initial_pose/<joint>`), and `LHipYawPitch` and `RHipYawPitch`
      must agree if both are named. On `other`, joint names must follow the name rule.
    * `velocity_fraction` (default 0.7, the paper's value for simulation) is the share
      of each joint's maximum velocity a move may use; it must be above 0 and at most 1.
    * `interpolation` (default `linear`) is how joint targets move between keyframes:
      at constant speed, or with the `minimum_jerk` profile.

    All violations are reported together.

    Args:
        idempotency_key (str | Unset):
        body (NewRobot): The server treats null in `velocity_fraction` and `interpolation` like an
            absent field.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | Robot]
     """


    kwargs = _get_kwargs(
        body=body,
idempotency_key=idempotency_key,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient,
    body: NewRobot,
    idempotency_key: str | Unset = UNSET,

) -> Problem | Robot | None:
    """ Register a robot

     Registers a robot under a unique name. Every recording of the robot must be sampled
    at `sample_rate_hz`. The `model` decides which joint table keyframes are checked
    against; `other` has no table, and the simulator cannot simulate it.

    Three optional fields configure the simulation:
    * `initial_pose` (joint name → angle in radians) is the pose every execution starts
      from. Joints it does not name take their StandInit angle; omitted or null means
      StandInit. It is checked like a keyframe's joints: on `nao-h25` and `nao-h21` every
      joint must be known to the model and within its limits (the 422 names the joint
      and the limits, at `/initial_pose/<joint>`), and `LHipYawPitch` and `RHipYawPitch`
      must agree if both are named. On `other`, joint names must follow the name rule.
    * `velocity_fraction` (default 0.7, the paper's value for simulation) is the share
      of each joint's maximum velocity a move may use; it must be above 0 and at most 1.
    * `interpolation` (default `linear`) is how joint targets move between keyframes:
      at constant speed, or with the `minimum_jerk` profile.

    All violations are reported together.

    Args:
        idempotency_key (str | Unset):
        body (NewRobot): The server treats null in `velocity_fraction` and `interpolation` like an
            absent field.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | Robot
     """


    return (await asyncio_detailed(
        client=client,
body=body,
idempotency_key=idempotency_key,

    )).parsed
