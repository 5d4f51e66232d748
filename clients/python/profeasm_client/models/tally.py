from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="Tally")



@_attrs_define
class Tally:
    """ 
        Attributes:
            count (int):
            of (int):
     """

    count: int
    of: int





    def to_dict(self) -> dict[str, Any]:
        count = self.count

        of = self.of


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "count": count,
            "of": of,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        count = d.pop("count")

        of = d.pop("of")

        tally = cls(
            count=count,
            of=of,
        )

        return tally

