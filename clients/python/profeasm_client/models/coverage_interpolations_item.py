from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="CoverageInterpolationsItem")



@_attrs_define
class CoverageInterpolationsItem:
    """ 
        Attributes:
            from_ (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            to (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            interpolation (int):
     """

    from_: str
    to: str
    interpolation: int





    def to_dict(self) -> dict[str, Any]:
        from_ = self.from_

        to = self.to

        interpolation = self.interpolation


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "from": from_,
            "to": to,
            "interpolation": interpolation,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        from_ = d.pop("from")

        to = d.pop("to")

        interpolation = d.pop("interpolation")

        coverage_interpolations_item = cls(
            from_=from_,
            to=to,
            interpolation=interpolation,
        )

        return coverage_interpolations_item

