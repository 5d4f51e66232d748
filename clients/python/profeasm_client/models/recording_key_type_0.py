from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.recording_key_type_0_kind import RecordingKeyType0Kind






T = TypeVar("T", bound="RecordingKeyType0")



@_attrs_define
class RecordingKeyType0:
    """ 
        Attributes:
            kind (RecordingKeyType0Kind):
            primitive (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
     """

    kind: RecordingKeyType0Kind
    primitive: str





    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        primitive = self.primitive


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "kind": kind,
            "primitive": primitive,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = RecordingKeyType0Kind(d.pop("kind"))




        primitive = d.pop("primitive")

        recording_key_type_0 = cls(
            kind=kind,
            primitive=primitive,
        )

        return recording_key_type_0

