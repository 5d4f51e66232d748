from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.problem import Problem
from ...types import File, FileTypes
from io import BytesIO
from typing import cast



def _get_kwargs(
    robot: str,
    id: int,

) -> dict[str, Any]:
    

    

    

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/robots/{robot}/trials/{id}.mcap".format(robot=quote(str(robot), safe=""),id=quote(str(id), safe=""),),
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> File | Problem | None:
    if response.status_code == 200:
        response_200 = File(
             payload = BytesIO(response.content)
        )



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[File | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    robot: str,
    id: int,
    *,
    client: AuthenticatedClient,

) -> Response[File | Problem]:
    """ Export a trial's body angles as a ROS 2 bag

     Writes the trial's body angles as an MCAP bag (zstd chunks, profile `ros2`) with one
    `sensor_msgs/msg/Imu` topic, `/imu/torso`, for Foxglove or `ros2 bag play`. Message k
    is stamped (and logged) at k / `sample_rate_hz` s from 0; its orientation is the roll
    AngleX and pitch AngleY with no yaw (tf2's `setRPY`), in frame `torso`; angular
    velocity and linear acceleration are marked not given (covariance −1, REP 145).
    Uploading the bag as a recording gives the angles back. A trial without body angles
    gets 409.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[File | Problem]
     """


    kwargs = _get_kwargs(
        robot=robot,
id=id,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    robot: str,
    id: int,
    *,
    client: AuthenticatedClient,

) -> File | Problem | None:
    """ Export a trial's body angles as a ROS 2 bag

     Writes the trial's body angles as an MCAP bag (zstd chunks, profile `ros2`) with one
    `sensor_msgs/msg/Imu` topic, `/imu/torso`, for Foxglove or `ros2 bag play`. Message k
    is stamped (and logged) at k / `sample_rate_hz` s from 0; its orientation is the roll
    AngleX and pitch AngleY with no yaw (tf2's `setRPY`), in frame `torso`; angular
    velocity and linear acceleration are marked not given (covariance −1, REP 145).
    Uploading the bag as a recording gives the angles back. A trial without body angles
    gets 409.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        File | Problem
     """


    return sync_detailed(
        robot=robot,
id=id,
client=client,

    ).parsed

async def asyncio_detailed(
    robot: str,
    id: int,
    *,
    client: AuthenticatedClient,

) -> Response[File | Problem]:
    """ Export a trial's body angles as a ROS 2 bag

     Writes the trial's body angles as an MCAP bag (zstd chunks, profile `ros2`) with one
    `sensor_msgs/msg/Imu` topic, `/imu/torso`, for Foxglove or `ros2 bag play`. Message k
    is stamped (and logged) at k / `sample_rate_hz` s from 0; its orientation is the roll
    AngleX and pitch AngleY with no yaw (tf2's `setRPY`), in frame `torso`; angular
    velocity and linear acceleration are marked not given (covariance −1, REP 145).
    Uploading the bag as a recording gives the angles back. A trial without body angles
    gets 409.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[File | Problem]
     """


    kwargs = _get_kwargs(
        robot=robot,
id=id,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    robot: str,
    id: int,
    *,
    client: AuthenticatedClient,

) -> File | Problem | None:
    """ Export a trial's body angles as a ROS 2 bag

     Writes the trial's body angles as an MCAP bag (zstd chunks, profile `ros2`) with one
    `sensor_msgs/msg/Imu` topic, `/imu/torso`, for Foxglove or `ros2 bag play`. Message k
    is stamped (and logged) at k / `sample_rate_hz` s from 0; its orientation is the roll
    AngleX and pitch AngleY with no yaw (tf2's `setRPY`), in frame `torso`; angular
    velocity and linear acceleration are marked not given (covariance −1, REP 145).
    Uploading the bag as a recording gives the angles back. A trial without body angles
    gets 409.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        id (int):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        File | Problem
     """


    return (await asyncio_detailed(
        robot=robot,
id=id,
client=client,

    )).parsed
