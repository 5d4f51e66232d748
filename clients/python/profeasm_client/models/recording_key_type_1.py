from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import Literal, cast






T = TypeVar("T", bound="RecordingKeyType1")



@_attrs_define
class RecordingKeyType1:
    """ 
        Attributes:
            kind (Literal['interpolation']):
            from_ (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            to (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
     """

    kind: Literal['interpolation']
    from_: str
    to: str





    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        from_ = self.from_

        to = self.to


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "kind": kind,
            "from": from_,
            "to": to,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = cast(Literal['interpolation'] , d.pop("kind"))
        if kind != 'interpolation':
            raise ValueError(f"kind must match const 'interpolation', got '{kind}'")

        from_ = d.pop("from")

        to = d.pop("to")

        recording_key_type_1 = cls(
            kind=kind,
            from_=from_,
            to=to,
        )

        return recording_key_type_1

