from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="UnsafeSegment")



@_attrs_define
class UnsafeSegment:
    """ The part of the stitched trajectory in which the prediction first passes the threshold.

        Attributes:
            index (int): Its position among the parts Fig. 2 marks: 0 is `single_{P1}` (never checked), then
                per later primitive its interpolation (odd) and its `start_single` part (even).
            name (str): The primitive of a `start_single` part, or `from-to` for an interpolation.
     """

    index: int
    name: str





    def to_dict(self) -> dict[str, Any]:
        index = self.index

        name = self.name


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "index": index,
            "name": name,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        index = d.pop("index")

        name = d.pop("name")

        unsafe_segment = cls(
            index=index,
            name=name,
        )

        return unsafe_segment

