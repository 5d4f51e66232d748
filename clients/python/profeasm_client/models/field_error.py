from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="FieldError")



@_attrs_define
class FieldError:
    """ 
        Attributes:
            pointer (str): A JSON Pointer (RFC 6901) into the request body, such as `/sequences/0/2`. For
                CSV uploads the query parameters count as top-level members, and a fault in the
                file's contents has the empty pointer `""`.
            detail (str):
     """

    pointer: str
    detail: str





    def to_dict(self) -> dict[str, Any]:
        pointer = self.pointer

        detail = self.detail


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "pointer": pointer,
            "detail": detail,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        pointer = d.pop("pointer")

        detail = d.pop("detail")

        field_error = cls(
            pointer=pointer,
            detail=detail,
        )

        return field_error

