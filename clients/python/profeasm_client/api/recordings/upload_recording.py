from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.problem import Problem
from ...models.recording_kind import RecordingKind
from ...models.recording_summary import RecordingSummary
from ...models.recording_upload import RecordingUpload
from ...models.upload_recording_delimiter import UploadRecordingDelimiter
from ...types import File, FileTypes
from ...types import UNSET, Unset
from io import BytesIO
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    body:    RecordingUpload  |     File  | Unset = UNSET,
    kind: RecordingKind | Unset = UNSET,
    primitive: str | Unset = UNSET,
    from_: str | Unset = UNSET,
    to: str | Unset = UNSET,
    sample_rate_hz: float | Unset = UNSET,
    delimiter: UploadRecordingDelimiter | Unset = UNSET,
    topic: str | Unset = UNSET,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    params: dict[str, Any] = {}

    json_kind: str | Unset = UNSET
    if not isinstance(kind, Unset):
        json_kind = kind.value

    params["kind"] = json_kind

    params["primitive"] = primitive

    params["from"] = from_

    params["to"] = to

    params["sample_rate_hz"] = sample_rate_hz

    json_delimiter: str | Unset = UNSET
    if not isinstance(delimiter, Unset):
        json_delimiter = delimiter.value

    params["delimiter"] = json_delimiter

    params["topic"] = topic


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/recordings".format(robot=quote(str(robot), safe=""),),
        "params": params,
    }

    if isinstance(body, RecordingUpload):
        _kwargs["json"] = body.to_dict()

        headers["Content-Type"] = "application/json"
    if isinstance(body, File):
        _kwargs["content"] = body.payload
        headers["Content-Type"] = "application/x-mcap"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | RecordingSummary | None:
    if response.status_code == 201:
        response_201 = RecordingSummary.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Problem | RecordingSummary]:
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
    body:    RecordingUpload  |     File  | Unset = UNSET,
    kind: RecordingKind | Unset = UNSET,
    primitive: str | Unset = UNSET,
    from_: str | Unset = UNSET,
    to: str | Unset = UNSET,
    sample_rate_hz: float | Unset = UNSET,
    delimiter: UploadRecordingDelimiter | Unset = UNSET,
    topic: str | Unset = UNSET,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | RecordingSummary]:
    """ Upload one iteration of a recording

     Stores body angles recorded during one execution of a primitive or an interpolation.
    The new recording is numbered as the next iteration of its key: the previous highest
    iteration for that key plus 1, starting at 1. The answer is the summary without the
    samples.

    There are three body formats:

    * `application/json`: a RecordingUpload. Query parameters are refused (400).
    * `text/csv`: a body-angle log, such as one polled from the robot's ALMemory. The
      header names the columns, in any order: the time in seconds (`t`, `time`, `Time`
      or `timestamp`) or in milliseconds (`t_ms` or `DCM/Time`), angle X (`angle_x`,
      `AngleX`, `AngX` or `Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value`)
      and angle Y (the same with Y). Other columns (accelerometer, gyroscope…) are
      ignored, and a leading index column (an empty first header cell, `index` or
      `Unnamed: 0`, as pandas writes) is accepted. Every row has as many cells as the
      header; times strictly increase; blank lines are skipped. The file is CSV as
      spreadsheets write it: an optional UTF-8 byte-order mark, quoted cells and headers,
      `\\n` or `\\r\\n` line ends, and cells separated by `,`, `;` or a tab (`delimiter`, or
      else the header's most frequent of them outside quotes); with `;` or a tab, decimals
      may be written with a comma (`0,25`). Times count from the
      first row. When every step is the robot's sample period (within 1 µs) the rows
      are the samples. Otherwise the log is resampled by linear interpolation at
      k / `sample_rate_hz` for k = 0, 1, … up to the last row's time. A log whose median
      step is over 1 s is refused as probably milliseconds in a seconds column. Errors
      name the line (and the column). The target goes into the query parameters `kind`,
      `primitive`, `from`, `to` and `sample_rate_hz`. The file must be UTF-8.
    * `application/x-mcap`: a ROS 2 bag in MCAP (rosbag2's default storage; zstd, lz4 or
      uncompressed chunks) with a `sensor_msgs/msg/Imu` topic in CDR, such as
      naoqi_driver's `/imu/torso`. Each message's orientation (IMU frame to a z-up,
      gravity-aligned frame) becomes AngleX = atan2(R21, R22) and
      AngleY = atan2(−R20, √(R21² + R22²)) of its rotation matrix R: roll and pitch, yaw
      ignored, AngleY > 0 leaning forward. Messages are timed by their header stamps (by
      their log times when every stamp is zero), sorted, and resampled as CSV logs are.
      With several IMU topics, `topic` chooses one; without it the answer is 422
      `urn:profeasm:problem:several-motions` listing them. A message whose orientation is
      not given (covariance −1), not a unit quaternion or not plain CDR is refused, by
      its number. The target goes into the query as for CSV.

    Any other `Content-Type` gets 415. A `single` or `start_single` recording names
    `primitive`; an `interpolation` names `from` and `to`, which must be two different
    primitives. Naming fields of the other kind is an error. All named primitives must
    exist (otherwise 422, not 404). If `sample_rate_hz` is given, it must equal the
    robot's rate. `angle_x` and `angle_y` must have equal lengths of 1 to 1000000 finite
    samples. Angles are in radians.

    In CSV and bag uploads the query string plays the JSON body's part, so one that does not
    deserialize (a missing or unknown `kind`, an invalid name, an unknown parameter)
    gets 422 like a JSON body would.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        kind (RecordingKind | Unset): `single`: a primitive executed from the initial pose.
            `start_single`: a primitive
            executed from its own first keyframe. `interpolation`: the motion from the last
            keyframe of one primitive to the first keyframe of another.
        primitive (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9,
            '_' and '-'.
        from_ (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_'
            and '-'.
        to (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and
            '-'.
        sample_rate_hz (float | Unset):
        delimiter (UploadRecordingDelimiter | Unset):
        topic (str | Unset):
        idempotency_key (str | Unset):
        body (RecordingUpload): One iteration of a recording, uploaded as JSON. `single` and
            `start_single` name
            `primitive`; `interpolation` names `from` and `to` (two different primitives).
        body (File): A ROS 2 bag in MCAP with a `sensor_msgs/msg/Imu` topic (see above).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | RecordingSummary]
     """


    kwargs = _get_kwargs(
        robot=robot,
body=body,
kind=kind,
primitive=primitive,
from_=from_,
to=to,
sample_rate_hz=sample_rate_hz,
delimiter=delimiter,
topic=topic,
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
    body:    RecordingUpload  |     File  | Unset = UNSET,
    kind: RecordingKind | Unset = UNSET,
    primitive: str | Unset = UNSET,
    from_: str | Unset = UNSET,
    to: str | Unset = UNSET,
    sample_rate_hz: float | Unset = UNSET,
    delimiter: UploadRecordingDelimiter | Unset = UNSET,
    topic: str | Unset = UNSET,
    idempotency_key: str | Unset = UNSET,

) -> Problem | RecordingSummary | None:
    """ Upload one iteration of a recording

     Stores body angles recorded during one execution of a primitive or an interpolation.
    The new recording is numbered as the next iteration of its key: the previous highest
    iteration for that key plus 1, starting at 1. The answer is the summary without the
    samples.

    There are three body formats:

    * `application/json`: a RecordingUpload. Query parameters are refused (400).
    * `text/csv`: a body-angle log, such as one polled from the robot's ALMemory. The
      header names the columns, in any order: the time in seconds (`t`, `time`, `Time`
      or `timestamp`) or in milliseconds (`t_ms` or `DCM/Time`), angle X (`angle_x`,
      `AngleX`, `AngX` or `Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value`)
      and angle Y (the same with Y). Other columns (accelerometer, gyroscope…) are
      ignored, and a leading index column (an empty first header cell, `index` or
      `Unnamed: 0`, as pandas writes) is accepted. Every row has as many cells as the
      header; times strictly increase; blank lines are skipped. The file is CSV as
      spreadsheets write it: an optional UTF-8 byte-order mark, quoted cells and headers,
      `\\n` or `\\r\\n` line ends, and cells separated by `,`, `;` or a tab (`delimiter`, or
      else the header's most frequent of them outside quotes); with `;` or a tab, decimals
      may be written with a comma (`0,25`). Times count from the
      first row. When every step is the robot's sample period (within 1 µs) the rows
      are the samples. Otherwise the log is resampled by linear interpolation at
      k / `sample_rate_hz` for k = 0, 1, … up to the last row's time. A log whose median
      step is over 1 s is refused as probably milliseconds in a seconds column. Errors
      name the line (and the column). The target goes into the query parameters `kind`,
      `primitive`, `from`, `to` and `sample_rate_hz`. The file must be UTF-8.
    * `application/x-mcap`: a ROS 2 bag in MCAP (rosbag2's default storage; zstd, lz4 or
      uncompressed chunks) with a `sensor_msgs/msg/Imu` topic in CDR, such as
      naoqi_driver's `/imu/torso`. Each message's orientation (IMU frame to a z-up,
      gravity-aligned frame) becomes AngleX = atan2(R21, R22) and
      AngleY = atan2(−R20, √(R21² + R22²)) of its rotation matrix R: roll and pitch, yaw
      ignored, AngleY > 0 leaning forward. Messages are timed by their header stamps (by
      their log times when every stamp is zero), sorted, and resampled as CSV logs are.
      With several IMU topics, `topic` chooses one; without it the answer is 422
      `urn:profeasm:problem:several-motions` listing them. A message whose orientation is
      not given (covariance −1), not a unit quaternion or not plain CDR is refused, by
      its number. The target goes into the query as for CSV.

    Any other `Content-Type` gets 415. A `single` or `start_single` recording names
    `primitive`; an `interpolation` names `from` and `to`, which must be two different
    primitives. Naming fields of the other kind is an error. All named primitives must
    exist (otherwise 422, not 404). If `sample_rate_hz` is given, it must equal the
    robot's rate. `angle_x` and `angle_y` must have equal lengths of 1 to 1000000 finite
    samples. Angles are in radians.

    In CSV and bag uploads the query string plays the JSON body's part, so one that does not
    deserialize (a missing or unknown `kind`, an invalid name, an unknown parameter)
    gets 422 like a JSON body would.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        kind (RecordingKind | Unset): `single`: a primitive executed from the initial pose.
            `start_single`: a primitive
            executed from its own first keyframe. `interpolation`: the motion from the last
            keyframe of one primitive to the first keyframe of another.
        primitive (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9,
            '_' and '-'.
        from_ (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_'
            and '-'.
        to (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and
            '-'.
        sample_rate_hz (float | Unset):
        delimiter (UploadRecordingDelimiter | Unset):
        topic (str | Unset):
        idempotency_key (str | Unset):
        body (RecordingUpload): One iteration of a recording, uploaded as JSON. `single` and
            `start_single` name
            `primitive`; `interpolation` names `from` and `to` (two different primitives).
        body (File): A ROS 2 bag in MCAP with a `sensor_msgs/msg/Imu` topic (see above).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | RecordingSummary
     """


    return sync_detailed(
        robot=robot,
client=client,
body=body,
kind=kind,
primitive=primitive,
from_=from_,
to=to,
sample_rate_hz=sample_rate_hz,
delimiter=delimiter,
topic=topic,
idempotency_key=idempotency_key,

    ).parsed

async def asyncio_detailed(
    robot: str,
    *,
    client: AuthenticatedClient,
    body:    RecordingUpload  |     File  | Unset = UNSET,
    kind: RecordingKind | Unset = UNSET,
    primitive: str | Unset = UNSET,
    from_: str | Unset = UNSET,
    to: str | Unset = UNSET,
    sample_rate_hz: float | Unset = UNSET,
    delimiter: UploadRecordingDelimiter | Unset = UNSET,
    topic: str | Unset = UNSET,
    idempotency_key: str | Unset = UNSET,

) -> Response[Problem | RecordingSummary]:
    """ Upload one iteration of a recording

     Stores body angles recorded during one execution of a primitive or an interpolation.
    The new recording is numbered as the next iteration of its key: the previous highest
    iteration for that key plus 1, starting at 1. The answer is the summary without the
    samples.

    There are three body formats:

    * `application/json`: a RecordingUpload. Query parameters are refused (400).
    * `text/csv`: a body-angle log, such as one polled from the robot's ALMemory. The
      header names the columns, in any order: the time in seconds (`t`, `time`, `Time`
      or `timestamp`) or in milliseconds (`t_ms` or `DCM/Time`), angle X (`angle_x`,
      `AngleX`, `AngX` or `Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value`)
      and angle Y (the same with Y). Other columns (accelerometer, gyroscope…) are
      ignored, and a leading index column (an empty first header cell, `index` or
      `Unnamed: 0`, as pandas writes) is accepted. Every row has as many cells as the
      header; times strictly increase; blank lines are skipped. The file is CSV as
      spreadsheets write it: an optional UTF-8 byte-order mark, quoted cells and headers,
      `\\n` or `\\r\\n` line ends, and cells separated by `,`, `;` or a tab (`delimiter`, or
      else the header's most frequent of them outside quotes); with `;` or a tab, decimals
      may be written with a comma (`0,25`). Times count from the
      first row. When every step is the robot's sample period (within 1 µs) the rows
      are the samples. Otherwise the log is resampled by linear interpolation at
      k / `sample_rate_hz` for k = 0, 1, … up to the last row's time. A log whose median
      step is over 1 s is refused as probably milliseconds in a seconds column. Errors
      name the line (and the column). The target goes into the query parameters `kind`,
      `primitive`, `from`, `to` and `sample_rate_hz`. The file must be UTF-8.
    * `application/x-mcap`: a ROS 2 bag in MCAP (rosbag2's default storage; zstd, lz4 or
      uncompressed chunks) with a `sensor_msgs/msg/Imu` topic in CDR, such as
      naoqi_driver's `/imu/torso`. Each message's orientation (IMU frame to a z-up,
      gravity-aligned frame) becomes AngleX = atan2(R21, R22) and
      AngleY = atan2(−R20, √(R21² + R22²)) of its rotation matrix R: roll and pitch, yaw
      ignored, AngleY > 0 leaning forward. Messages are timed by their header stamps (by
      their log times when every stamp is zero), sorted, and resampled as CSV logs are.
      With several IMU topics, `topic` chooses one; without it the answer is 422
      `urn:profeasm:problem:several-motions` listing them. A message whose orientation is
      not given (covariance −1), not a unit quaternion or not plain CDR is refused, by
      its number. The target goes into the query as for CSV.

    Any other `Content-Type` gets 415. A `single` or `start_single` recording names
    `primitive`; an `interpolation` names `from` and `to`, which must be two different
    primitives. Naming fields of the other kind is an error. All named primitives must
    exist (otherwise 422, not 404). If `sample_rate_hz` is given, it must equal the
    robot's rate. `angle_x` and `angle_y` must have equal lengths of 1 to 1000000 finite
    samples. Angles are in radians.

    In CSV and bag uploads the query string plays the JSON body's part, so one that does not
    deserialize (a missing or unknown `kind`, an invalid name, an unknown parameter)
    gets 422 like a JSON body would.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        kind (RecordingKind | Unset): `single`: a primitive executed from the initial pose.
            `start_single`: a primitive
            executed from its own first keyframe. `interpolation`: the motion from the last
            keyframe of one primitive to the first keyframe of another.
        primitive (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9,
            '_' and '-'.
        from_ (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_'
            and '-'.
        to (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and
            '-'.
        sample_rate_hz (float | Unset):
        delimiter (UploadRecordingDelimiter | Unset):
        topic (str | Unset):
        idempotency_key (str | Unset):
        body (RecordingUpload): One iteration of a recording, uploaded as JSON. `single` and
            `start_single` name
            `primitive`; `interpolation` names `from` and `to` (two different primitives).
        body (File): A ROS 2 bag in MCAP with a `sensor_msgs/msg/Imu` topic (see above).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | RecordingSummary]
     """


    kwargs = _get_kwargs(
        robot=robot,
body=body,
kind=kind,
primitive=primitive,
from_=from_,
to=to,
sample_rate_hz=sample_rate_hz,
delimiter=delimiter,
topic=topic,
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
    body:    RecordingUpload  |     File  | Unset = UNSET,
    kind: RecordingKind | Unset = UNSET,
    primitive: str | Unset = UNSET,
    from_: str | Unset = UNSET,
    to: str | Unset = UNSET,
    sample_rate_hz: float | Unset = UNSET,
    delimiter: UploadRecordingDelimiter | Unset = UNSET,
    topic: str | Unset = UNSET,
    idempotency_key: str | Unset = UNSET,

) -> Problem | RecordingSummary | None:
    """ Upload one iteration of a recording

     Stores body angles recorded during one execution of a primitive or an interpolation.
    The new recording is numbered as the next iteration of its key: the previous highest
    iteration for that key plus 1, starting at 1. The answer is the summary without the
    samples.

    There are three body formats:

    * `application/json`: a RecordingUpload. Query parameters are refused (400).
    * `text/csv`: a body-angle log, such as one polled from the robot's ALMemory. The
      header names the columns, in any order: the time in seconds (`t`, `time`, `Time`
      or `timestamp`) or in milliseconds (`t_ms` or `DCM/Time`), angle X (`angle_x`,
      `AngleX`, `AngX` or `Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value`)
      and angle Y (the same with Y). Other columns (accelerometer, gyroscope…) are
      ignored, and a leading index column (an empty first header cell, `index` or
      `Unnamed: 0`, as pandas writes) is accepted. Every row has as many cells as the
      header; times strictly increase; blank lines are skipped. The file is CSV as
      spreadsheets write it: an optional UTF-8 byte-order mark, quoted cells and headers,
      `\\n` or `\\r\\n` line ends, and cells separated by `,`, `;` or a tab (`delimiter`, or
      else the header's most frequent of them outside quotes); with `;` or a tab, decimals
      may be written with a comma (`0,25`). Times count from the
      first row. When every step is the robot's sample period (within 1 µs) the rows
      are the samples. Otherwise the log is resampled by linear interpolation at
      k / `sample_rate_hz` for k = 0, 1, … up to the last row's time. A log whose median
      step is over 1 s is refused as probably milliseconds in a seconds column. Errors
      name the line (and the column). The target goes into the query parameters `kind`,
      `primitive`, `from`, `to` and `sample_rate_hz`. The file must be UTF-8.
    * `application/x-mcap`: a ROS 2 bag in MCAP (rosbag2's default storage; zstd, lz4 or
      uncompressed chunks) with a `sensor_msgs/msg/Imu` topic in CDR, such as
      naoqi_driver's `/imu/torso`. Each message's orientation (IMU frame to a z-up,
      gravity-aligned frame) becomes AngleX = atan2(R21, R22) and
      AngleY = atan2(−R20, √(R21² + R22²)) of its rotation matrix R: roll and pitch, yaw
      ignored, AngleY > 0 leaning forward. Messages are timed by their header stamps (by
      their log times when every stamp is zero), sorted, and resampled as CSV logs are.
      With several IMU topics, `topic` chooses one; without it the answer is 422
      `urn:profeasm:problem:several-motions` listing them. A message whose orientation is
      not given (covariance −1), not a unit quaternion or not plain CDR is refused, by
      its number. The target goes into the query as for CSV.

    Any other `Content-Type` gets 415. A `single` or `start_single` recording names
    `primitive`; an `interpolation` names `from` and `to`, which must be two different
    primitives. Naming fields of the other kind is an error. All named primitives must
    exist (otherwise 422, not 404). If `sample_rate_hz` is given, it must equal the
    robot's rate. `angle_x` and `angle_y` must have equal lengths of 1 to 1000000 finite
    samples. Angles are in radians.

    In CSV and bag uploads the query string plays the JSON body's part, so one that does not
    deserialize (a missing or unknown `kind`, an invalid name, an unknown parameter)
    gets 422 like a JSON body would.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        kind (RecordingKind | Unset): `single`: a primitive executed from the initial pose.
            `start_single`: a primitive
            executed from its own first keyframe. `interpolation`: the motion from the last
            keyframe of one primitive to the first keyframe of another.
        primitive (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9,
            '_' and '-'.
        from_ (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_'
            and '-'.
        to (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and
            '-'.
        sample_rate_hz (float | Unset):
        delimiter (UploadRecordingDelimiter | Unset):
        topic (str | Unset):
        idempotency_key (str | Unset):
        body (RecordingUpload): One iteration of a recording, uploaded as JSON. `single` and
            `start_single` name
            `primitive`; `interpolation` names `from` and `to` (two different primitives).
        body (File): A ROS 2 bag in MCAP with a `sensor_msgs/msg/Imu` topic (see above).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | RecordingSummary
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
body=body,
kind=kind,
primitive=primitive,
from_=from_,
to=to,
sample_rate_hz=sample_rate_hz,
delimiter=delimiter,
topic=topic,
idempotency_key=idempotency_key,

    )).parsed
