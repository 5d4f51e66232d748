from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.recording_kind import RecordingKind
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="RecordingUpload")



@_attrs_define
class RecordingUpload:
    """ One iteration of a recording, uploaded as JSON. `single` and `start_single` name
    `primitive`; `interpolation` names `from` and `to` (two different primitives).

        Attributes:
            kind (RecordingKind): `single`: a primitive executed from the initial pose. `start_single`: a primitive
                executed from its own first keyframe. `interpolation`: the motion from the last
                keyframe of one primitive to the first keyframe of another.
            angle_x (list[float]): Body angle X per sample, in radians.
            angle_y (list[float]): Body angle Y per sample, in radians. It must have as many samples as angle_x.
            primitive (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            from_ (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            to (str | Unset): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            sample_rate_hz (float | Unset): Optional. If given, it must equal the robot's `sample_rate_hz`.
     """

    kind: RecordingKind
    angle_x: list[float]
    angle_y: list[float]
    primitive: str | Unset = UNSET
    from_: str | Unset = UNSET
    to: str | Unset = UNSET
    sample_rate_hz: float | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        angle_x = self.angle_x



        angle_y = self.angle_y



        primitive = self.primitive

        from_ = self.from_

        to = self.to

        sample_rate_hz = self.sample_rate_hz


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "kind": kind,
            "angle_x": angle_x,
            "angle_y": angle_y,
        })
        if primitive is not UNSET:
            field_dict["primitive"] = primitive
        if from_ is not UNSET:
            field_dict["from"] = from_
        if to is not UNSET:
            field_dict["to"] = to
        if sample_rate_hz is not UNSET:
            field_dict["sample_rate_hz"] = sample_rate_hz

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = RecordingKind(d.pop("kind"))




        angle_x = cast(list[float], d.pop("angle_x"))


        angle_y = cast(list[float], d.pop("angle_y"))


        primitive = d.pop("primitive", UNSET)

        from_ = d.pop("from", UNSET)

        to = d.pop("to", UNSET)

        sample_rate_hz = d.pop("sample_rate_hz", UNSET)

        recording_upload = cls(
            kind=kind,
            angle_x=angle_x,
            angle_y=angle_y,
            primitive=primitive,
            from_=from_,
            to=to,
            sample_rate_hz=sample_rate_hz,
        )

        return recording_upload

