from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.new_primitive import NewPrimitive
from ...models.primitive import Primitive
from ...models.problem import Problem
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    robot: str,
    *,
    body: NewPrimitive,
    name: str | Unset = UNSET,
    labels: str | Unset = UNSET,
    timeline: str | Unset = UNSET,
    part: str | Unset = UNSET,
    idempotency_key: str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key



    

    params: dict[str, Any] = {}

    params["name"] = name

    params["labels"] = labels

    params["timeline"] = timeline

    params["part"] = part


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/robots/{robot}/primitives".format(robot=quote(str(robot), safe=""),),
        "params": params,
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Primitive | Problem | None:
    if response.status_code == 201:
        response_201 = Primitive.from_dict(response.json())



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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Primitive | Problem]:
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
    body: NewPrimitive,
    name: str | Unset = UNSET,
    labels: str | Unset = UNSET,
    timeline: str | Unset = UNSET,
    part: str | Unset = UNSET,
    idempotency_key: str | Unset = UNSET,

) -> Response[Primitive | Problem]:
    """ Register a motion primitive

     Registers a motion primitive of the robot. The name must be unique within the robot.
    Predictions use `labels`: `generate` picks one primitive per requested label.

    The body is either JSON (a NewPrimitive) or a keyframe file exported by the tools NAO
    users already have, with the name and labels in the query string:

    * `text/x-webots-motion`: a Webots `.motion` file. One keyframe per pose; the first
      keyframe's `duration_s` is the first pose's time, every later one the time since
      the pose before. Times are `M:S:MS`, `S:MS` or `MS` where the last field is whole
      milliseconds (it may exceed 999) and must strictly increase. `*` means "no value
      for this joint in this pose": the joint is left out of that keyframe, so it keeps
      its previous angle. The first empty line ends the file. Pose names may repeat.
      Webots' NAO has eight finger motors per hand instead of `LHand`/`RHand`: the
      columns `LPhalanx1`…`LPhalanx8` become `LHand` (their mean), likewise for the right.
    * `text/x-choregraphe-python`: Choregraphe's "simplified" (`angleInterpolation`,
      keys are angles) or "bezier" (`angleInterpolationBezier`, keys are
      `[angle, [type, dTime, dAngle], [type, dTime, dAngle]]`) Python export. The file is
      never executed: a tokenizer reads the `names.append`, `times.append` and
      `keys.append` calls and ignores every other statement. Each joint has its own
      times; the keyframes are at the union of all joints' times, and a joint appears in
      a keyframe when the time is within its own first and last key, valued by its curve
      (piecewise linear for the simplified export, the Bézier curve for the bezier one).
      `\\n`, `\\r\\n` and a lone `\\r` each end a line. A file may hold several exports, each
      in its own function (`def happy():`) or starting with new lists (a second
      `names = list()`): `part` chooses one.
    * `application/x-choregraphe-xar`: a Choregraphe `behavior.xar` (or `.anim`) timeline.
      The motion is its timeline with unmuted curve keys; where several have them,
      `timeline` chooses one. Frames become seconds by the timeline's `fps` from its
      `start_frame`; degree curves become radians; keys without tangents get
      Choregraphe's automatic Bézier tangents. Ragged curves merge as above.

    A file with several motions and no `timeline` or `part` (or one that picks none, or
    several) gets 422 `urn:profeasm:problem:several-motions`, whose `candidates` describe
    every motion of the file.

    A file import fits the file to the robot's model: angles past a joint's limits are
    set to the limit (listed unless within 1e-6 rad of it), and `RHipYawPitch` takes `LHipYawPitch`'s
    angle when they differ
    (one motor). The answer's `import.clamps` lists every such change. Joints of the
    NAO that the model lacks (the H21's wrists and hands) are left out and listed in
    `import.dropped_joints`. A joint no NAO has gets 422 naming it. A file that does not
    parse gets 422 whose `errors[0].detail` names the line and what is wrong. Files must
    be UTF-8. The query parameters play the JSON body's part, so a missing or invalid
    `name` or an unknown parameter gets 422.

    `keyframes` may be omitted (or null) for a primitive that only exists through its
    recordings. If keyframes are given, there must be between 1 and 10000 of them. Each
    `duration_s` must be above 0 and at most 600; the first one may also be 0, which
    means as fast as the robot's `velocity_fraction` allows. On `nao-h25` and `nao-h21` robots,
    every joint must be known to the model and every angle (in radians) must be within
    the joint's limits. `LHipYawPitch` and `RHipYawPitch` are one motor, so if both are
    named they must have the same angle. On `other` robots, joint names must follow the
    name rule and angles must be finite. All violations are reported together.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        name (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_'
            and '-'.
        labels (str | Unset):
        timeline (str | Unset):
        part (str | Unset):
        idempotency_key (str | Unset):
        body (NewPrimitive):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Primitive | Problem]
     """


    kwargs = _get_kwargs(
        robot=robot,
body=body,
name=name,
labels=labels,
timeline=timeline,
part=part,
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
    body: NewPrimitive,
    name: str | Unset = UNSET,
    labels: str | Unset = UNSET,
    timeline: str | Unset = UNSET,
    part: str | Unset = UNSET,
    idempotency_key: str | Unset = UNSET,

) -> Primitive | Problem | None:
    """ Register a motion primitive

     Registers a motion primitive of the robot. The name must be unique within the robot.
    Predictions use `labels`: `generate` picks one primitive per requested label.

    The body is either JSON (a NewPrimitive) or a keyframe file exported by the tools NAO
    users already have, with the name and labels in the query string:

    * `text/x-webots-motion`: a Webots `.motion` file. One keyframe per pose; the first
      keyframe's `duration_s` is the first pose's time, every later one the time since
      the pose before. Times are `M:S:MS`, `S:MS` or `MS` where the last field is whole
      milliseconds (it may exceed 999) and must strictly increase. `*` means "no value
      for this joint in this pose": the joint is left out of that keyframe, so it keeps
      its previous angle. The first empty line ends the file. Pose names may repeat.
      Webots' NAO has eight finger motors per hand instead of `LHand`/`RHand`: the
      columns `LPhalanx1`…`LPhalanx8` become `LHand` (their mean), likewise for the right.
    * `text/x-choregraphe-python`: Choregraphe's "simplified" (`angleInterpolation`,
      keys are angles) or "bezier" (`angleInterpolationBezier`, keys are
      `[angle, [type, dTime, dAngle], [type, dTime, dAngle]]`) Python export. The file is
      never executed: a tokenizer reads the `names.append`, `times.append` and
      `keys.append` calls and ignores every other statement. Each joint has its own
      times; the keyframes are at the union of all joints' times, and a joint appears in
      a keyframe when the time is within its own first and last key, valued by its curve
      (piecewise linear for the simplified export, the Bézier curve for the bezier one).
      `\\n`, `\\r\\n` and a lone `\\r` each end a line. A file may hold several exports, each
      in its own function (`def happy():`) or starting with new lists (a second
      `names = list()`): `part` chooses one.
    * `application/x-choregraphe-xar`: a Choregraphe `behavior.xar` (or `.anim`) timeline.
      The motion is its timeline with unmuted curve keys; where several have them,
      `timeline` chooses one. Frames become seconds by the timeline's `fps` from its
      `start_frame`; degree curves become radians; keys without tangents get
      Choregraphe's automatic Bézier tangents. Ragged curves merge as above.

    A file with several motions and no `timeline` or `part` (or one that picks none, or
    several) gets 422 `urn:profeasm:problem:several-motions`, whose `candidates` describe
    every motion of the file.

    A file import fits the file to the robot's model: angles past a joint's limits are
    set to the limit (listed unless within 1e-6 rad of it), and `RHipYawPitch` takes `LHipYawPitch`'s
    angle when they differ
    (one motor). The answer's `import.clamps` lists every such change. Joints of the
    NAO that the model lacks (the H21's wrists and hands) are left out and listed in
    `import.dropped_joints`. A joint no NAO has gets 422 naming it. A file that does not
    parse gets 422 whose `errors[0].detail` names the line and what is wrong. Files must
    be UTF-8. The query parameters play the JSON body's part, so a missing or invalid
    `name` or an unknown parameter gets 422.

    `keyframes` may be omitted (or null) for a primitive that only exists through its
    recordings. If keyframes are given, there must be between 1 and 10000 of them. Each
    `duration_s` must be above 0 and at most 600; the first one may also be 0, which
    means as fast as the robot's `velocity_fraction` allows. On `nao-h25` and `nao-h21` robots,
    every joint must be known to the model and every angle (in radians) must be within
    the joint's limits. `LHipYawPitch` and `RHipYawPitch` are one motor, so if both are
    named they must have the same angle. On `other` robots, joint names must follow the
    name rule and angles must be finite. All violations are reported together.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        name (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_'
            and '-'.
        labels (str | Unset):
        timeline (str | Unset):
        part (str | Unset):
        idempotency_key (str | Unset):
        body (NewPrimitive):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Primitive | Problem
     """


    return sync_detailed(
        robot=robot,
client=client,
body=body,
name=name,
labels=labels,
timeline=timeline,
part=part,
idempotency_key=idempotency_key,

    ).parsed

async def asyncio_detailed(
    robot: str,
    *,
    client: AuthenticatedClient,
    body: NewPrimitive,
    name: str | Unset = UNSET,
    labels: str | Unset = UNSET,
    timeline: str | Unset = UNSET,
    part: str | Unset = UNSET,
    idempotency_key: str | Unset = UNSET,

) -> Response[Primitive | Problem]:
    """ Register a motion primitive

     Registers a motion primitive of the robot. The name must be unique within the robot.
    Predictions use `labels`: `generate` picks one primitive per requested label.

    The body is either JSON (a NewPrimitive) or a keyframe file exported by the tools NAO
    users already have, with the name and labels in the query string:

    * `text/x-webots-motion`: a Webots `.motion` file. One keyframe per pose; the first
      keyframe's `duration_s` is the first pose's time, every later one the time since
      the pose before. Times are `M:S:MS`, `S:MS` or `MS` where the last field is whole
      milliseconds (it may exceed 999) and must strictly increase. `*` means "no value
      for this joint in this pose": the joint is left out of that keyframe, so it keeps
      its previous angle. The first empty line ends the file. Pose names may repeat.
      Webots' NAO has eight finger motors per hand instead of `LHand`/`RHand`: the
      columns `LPhalanx1`…`LPhalanx8` become `LHand` (their mean), likewise for the right.
    * `text/x-choregraphe-python`: Choregraphe's "simplified" (`angleInterpolation`,
      keys are angles) or "bezier" (`angleInterpolationBezier`, keys are
      `[angle, [type, dTime, dAngle], [type, dTime, dAngle]]`) Python export. The file is
      never executed: a tokenizer reads the `names.append`, `times.append` and
      `keys.append` calls and ignores every other statement. Each joint has its own
      times; the keyframes are at the union of all joints' times, and a joint appears in
      a keyframe when the time is within its own first and last key, valued by its curve
      (piecewise linear for the simplified export, the Bézier curve for the bezier one).
      `\\n`, `\\r\\n` and a lone `\\r` each end a line. A file may hold several exports, each
      in its own function (`def happy():`) or starting with new lists (a second
      `names = list()`): `part` chooses one.
    * `application/x-choregraphe-xar`: a Choregraphe `behavior.xar` (or `.anim`) timeline.
      The motion is its timeline with unmuted curve keys; where several have them,
      `timeline` chooses one. Frames become seconds by the timeline's `fps` from its
      `start_frame`; degree curves become radians; keys without tangents get
      Choregraphe's automatic Bézier tangents. Ragged curves merge as above.

    A file with several motions and no `timeline` or `part` (or one that picks none, or
    several) gets 422 `urn:profeasm:problem:several-motions`, whose `candidates` describe
    every motion of the file.

    A file import fits the file to the robot's model: angles past a joint's limits are
    set to the limit (listed unless within 1e-6 rad of it), and `RHipYawPitch` takes `LHipYawPitch`'s
    angle when they differ
    (one motor). The answer's `import.clamps` lists every such change. Joints of the
    NAO that the model lacks (the H21's wrists and hands) are left out and listed in
    `import.dropped_joints`. A joint no NAO has gets 422 naming it. A file that does not
    parse gets 422 whose `errors[0].detail` names the line and what is wrong. Files must
    be UTF-8. The query parameters play the JSON body's part, so a missing or invalid
    `name` or an unknown parameter gets 422.

    `keyframes` may be omitted (or null) for a primitive that only exists through its
    recordings. If keyframes are given, there must be between 1 and 10000 of them. Each
    `duration_s` must be above 0 and at most 600; the first one may also be 0, which
    means as fast as the robot's `velocity_fraction` allows. On `nao-h25` and `nao-h21` robots,
    every joint must be known to the model and every angle (in radians) must be within
    the joint's limits. `LHipYawPitch` and `RHipYawPitch` are one motor, so if both are
    named they must have the same angle. On `other` robots, joint names must follow the
    name rule and angles must be finite. All violations are reported together.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        name (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_'
            and '-'.
        labels (str | Unset):
        timeline (str | Unset):
        part (str | Unset):
        idempotency_key (str | Unset):
        body (NewPrimitive):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Primitive | Problem]
     """


    kwargs = _get_kwargs(
        robot=robot,
body=body,
name=name,
labels=labels,
timeline=timeline,
part=part,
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
    body: NewPrimitive,
    name: str | Unset = UNSET,
    labels: str | Unset = UNSET,
    timeline: str | Unset = UNSET,
    part: str | Unset = UNSET,
    idempotency_key: str | Unset = UNSET,

) -> Primitive | Problem | None:
    """ Register a motion primitive

     Registers a motion primitive of the robot. The name must be unique within the robot.
    Predictions use `labels`: `generate` picks one primitive per requested label.

    The body is either JSON (a NewPrimitive) or a keyframe file exported by the tools NAO
    users already have, with the name and labels in the query string:

    * `text/x-webots-motion`: a Webots `.motion` file. One keyframe per pose; the first
      keyframe's `duration_s` is the first pose's time, every later one the time since
      the pose before. Times are `M:S:MS`, `S:MS` or `MS` where the last field is whole
      milliseconds (it may exceed 999) and must strictly increase. `*` means "no value
      for this joint in this pose": the joint is left out of that keyframe, so it keeps
      its previous angle. The first empty line ends the file. Pose names may repeat.
      Webots' NAO has eight finger motors per hand instead of `LHand`/`RHand`: the
      columns `LPhalanx1`…`LPhalanx8` become `LHand` (their mean), likewise for the right.
    * `text/x-choregraphe-python`: Choregraphe's "simplified" (`angleInterpolation`,
      keys are angles) or "bezier" (`angleInterpolationBezier`, keys are
      `[angle, [type, dTime, dAngle], [type, dTime, dAngle]]`) Python export. The file is
      never executed: a tokenizer reads the `names.append`, `times.append` and
      `keys.append` calls and ignores every other statement. Each joint has its own
      times; the keyframes are at the union of all joints' times, and a joint appears in
      a keyframe when the time is within its own first and last key, valued by its curve
      (piecewise linear for the simplified export, the Bézier curve for the bezier one).
      `\\n`, `\\r\\n` and a lone `\\r` each end a line. A file may hold several exports, each
      in its own function (`def happy():`) or starting with new lists (a second
      `names = list()`): `part` chooses one.
    * `application/x-choregraphe-xar`: a Choregraphe `behavior.xar` (or `.anim`) timeline.
      The motion is its timeline with unmuted curve keys; where several have them,
      `timeline` chooses one. Frames become seconds by the timeline's `fps` from its
      `start_frame`; degree curves become radians; keys without tangents get
      Choregraphe's automatic Bézier tangents. Ragged curves merge as above.

    A file with several motions and no `timeline` or `part` (or one that picks none, or
    several) gets 422 `urn:profeasm:problem:several-motions`, whose `candidates` describe
    every motion of the file.

    A file import fits the file to the robot's model: angles past a joint's limits are
    set to the limit (listed unless within 1e-6 rad of it), and `RHipYawPitch` takes `LHipYawPitch`'s
    angle when they differ
    (one motor). The answer's `import.clamps` lists every such change. Joints of the
    NAO that the model lacks (the H21's wrists and hands) are left out and listed in
    `import.dropped_joints`. A joint no NAO has gets 422 naming it. A file that does not
    parse gets 422 whose `errors[0].detail` names the line and what is wrong. Files must
    be UTF-8. The query parameters play the JSON body's part, so a missing or invalid
    `name` or an unknown parameter gets 422.

    `keyframes` may be omitted (or null) for a primitive that only exists through its
    recordings. If keyframes are given, there must be between 1 and 10000 of them. Each
    `duration_s` must be above 0 and at most 600; the first one may also be 0, which
    means as fast as the robot's `velocity_fraction` allows. On `nao-h25` and `nao-h21` robots,
    every joint must be known to the model and every angle (in radians) must be within
    the joint's limits. `LHipYawPitch` and `RHipYawPitch` are one motor, so if both are
    named they must have the same angle. On `other` robots, joint names must follow the
    name rule and angles must be finite. All violations are reported together.

    Args:
        robot (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
        name (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_'
            and '-'.
        labels (str | Unset):
        timeline (str | Unset):
        part (str | Unset):
        idempotency_key (str | Unset):
        body (NewPrimitive):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Primitive | Problem
     """


    return (await asyncio_detailed(
        robot=robot,
client=client,
body=body,
name=name,
labels=labels,
timeline=timeline,
part=part,
idempotency_key=idempotency_key,

    )).parsed
