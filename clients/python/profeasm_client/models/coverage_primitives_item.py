from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="CoveragePrimitivesItem")



@_attrs_define
class CoveragePrimitivesItem:
    """ 
        Attributes:
            name (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            single (int):
            start_single (int):
            single_falling (int):
            start_single_falling (int):
     """

    name: str
    single: int
    start_single: int
    single_falling: int
    start_single_falling: int





    def to_dict(self) -> dict[str, Any]:
        name = self.name

        single = self.single

        start_single = self.start_single

        single_falling = self.single_falling

        start_single_falling = self.start_single_falling


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "name": name,
            "single": single,
            "start_single": start_single,
            "single_falling": single_falling,
            "start_single_falling": start_single_falling,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        single = d.pop("single")

        start_single = d.pop("start_single")

        single_falling = d.pop("single_falling")

        start_single_falling = d.pop("start_single_falling")

        coverage_primitives_item = cls(
            name=name,
            single=single,
            start_single=start_single,
            single_falling=single_falling,
            start_single_falling=start_single_falling,
        )

        return coverage_primitives_item

