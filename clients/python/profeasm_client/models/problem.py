from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.export_candidate import ExportCandidate
  from ..models.field_error import FieldError
  from ..models.recording_key_type_0 import RecordingKeyType0
  from ..models.recording_key_type_1 import RecordingKeyType1
  from ..models.timeline_candidate import TimelineCandidate
  from ..models.topic_candidate import TopicCandidate





T = TypeVar("T", bound="Problem")



@_attrs_define
class Problem:
    """ An RFC 9457 problem document.

        Attributes:
            type_ (str): urn:profeasm:problem:<slug>, for example `not-found`, `invalid-input` or `missing-recordings`.
            title (str): The status's reason phrase.
            status (int):
            detail (str): A sentence about this occurrence.
            errors (list[FieldError] | Unset): Only with type `urn:profeasm:problem:invalid-input`. It lists every offending
                field.
            missing (list[RecordingKeyType0 | RecordingKeyType1] | Unset): Only with type `urn:profeasm:problem:missing-
                recordings`. It lists every recording key the prediction (or evaluation) needs but the robot lacks.
            candidates (list[ExportCandidate | TimelineCandidate | TopicCandidate] | Unset): Only with type
                `urn:profeasm:problem:several-motions`. It describes every motion of the imported file, for `timeline` or `part`
                to choose, or every IMU topic of a bag, for `topic`.
     """

    type_: str
    title: str
    status: int
    detail: str
    errors: list[FieldError] | Unset = UNSET
    missing: list[RecordingKeyType0 | RecordingKeyType1] | Unset = UNSET
    candidates: list[ExportCandidate | TimelineCandidate | TopicCandidate] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.export_candidate import ExportCandidate # noqa: PLC0415
        from ..models.field_error import FieldError # noqa: PLC0415
        from ..models.recording_key_type_0 import RecordingKeyType0 # noqa: PLC0415
        from ..models.recording_key_type_1 import RecordingKeyType1 # noqa: PLC0415
        from ..models.timeline_candidate import TimelineCandidate # noqa: PLC0415
        from ..models.topic_candidate import TopicCandidate # noqa: PLC0415
        type_ = self.type_

        title = self.title

        status = self.status

        detail = self.detail

        errors: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.errors, Unset):
            errors = []
            for errors_item_data in self.errors:
                errors_item = errors_item_data.to_dict()
                errors.append(errors_item)



        missing: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.missing, Unset):
            missing = []
            for missing_item_data in self.missing:
                missing_item: dict[str, Any]
                if isinstance(missing_item_data, RecordingKeyType0):
                    missing_item = missing_item_data.to_dict()
                else:
                    missing_item = missing_item_data.to_dict()

                missing.append(missing_item)



        candidates: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.candidates, Unset):
            candidates = []
            for candidates_item_data in self.candidates:
                candidates_item: dict[str, Any]
                if isinstance(candidates_item_data, TimelineCandidate):
                    candidates_item = candidates_item_data.to_dict()
                elif isinstance(candidates_item_data, ExportCandidate):
                    candidates_item = candidates_item_data.to_dict()
                else:
                    candidates_item = candidates_item_data.to_dict()

                candidates.append(candidates_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "type": type_,
            "title": title,
            "status": status,
            "detail": detail,
        })
        if errors is not UNSET:
            field_dict["errors"] = errors
        if missing is not UNSET:
            field_dict["missing"] = missing
        if candidates is not UNSET:
            field_dict["candidates"] = candidates

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.export_candidate import ExportCandidate # noqa: PLC0415
        from ..models.field_error import FieldError # noqa: PLC0415
        from ..models.recording_key_type_0 import RecordingKeyType0 # noqa: PLC0415
        from ..models.recording_key_type_1 import RecordingKeyType1 # noqa: PLC0415
        from ..models.timeline_candidate import TimelineCandidate # noqa: PLC0415
        from ..models.topic_candidate import TopicCandidate # noqa: PLC0415
        d = dict(src_dict)
        type_ = d.pop("type")

        title = d.pop("title")

        status = d.pop("status")

        detail = d.pop("detail")

        _errors = d.pop("errors", UNSET)
        errors: list[FieldError] | Unset = UNSET
        if _errors is not UNSET:
            errors = []
            for errors_item_data in _errors:
                errors_item = FieldError.from_dict(errors_item_data)



                errors.append(errors_item)


        _missing = d.pop("missing", UNSET)
        missing: list[RecordingKeyType0 | RecordingKeyType1] | Unset = UNSET
        if _missing is not UNSET:
            missing = []
            for missing_item_data in _missing:
                def _parse_missing_item(data: object) -> RecordingKeyType0 | RecordingKeyType1:
                    try:
                        if not isinstance(data, dict):
                            raise TypeError()
                        componentsschemas_recording_key_type_0 = RecordingKeyType0.from_dict(data)



                        return componentsschemas_recording_key_type_0
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_recording_key_type_1 = RecordingKeyType1.from_dict(data)



                    return componentsschemas_recording_key_type_1

                missing_item = _parse_missing_item(missing_item_data)

                missing.append(missing_item)


        _candidates = d.pop("candidates", UNSET)
        candidates: list[ExportCandidate | TimelineCandidate | TopicCandidate] | Unset = UNSET
        if _candidates is not UNSET:
            candidates = []
            for candidates_item_data in _candidates:
                def _parse_candidates_item(data: object) -> ExportCandidate | TimelineCandidate | TopicCandidate:
                    try:
                        if not isinstance(data, dict):
                            raise TypeError()
                        candidates_item_type_0 = TimelineCandidate.from_dict(data)



                        return candidates_item_type_0
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    try:
                        if not isinstance(data, dict):
                            raise TypeError()
                        candidates_item_type_1 = ExportCandidate.from_dict(data)



                        return candidates_item_type_1
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    if not isinstance(data, dict):
                        raise TypeError()
                    candidates_item_type_2 = TopicCandidate.from_dict(data)



                    return candidates_item_type_2

                candidates_item = _parse_candidates_item(candidates_item_data)

                candidates.append(candidates_item)


        problem = cls(
            type_=type_,
            title=title,
            status=status,
            detail=detail,
            errors=errors,
            missing=missing,
            candidates=candidates,
        )

        return problem

