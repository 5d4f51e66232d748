from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="SearchResult")



@_attrs_define
class SearchResult:
    """ 
        Attributes:
            sequence (list[str]):
            peak_abs_angle (float): Largest |angle| of the predicted trajectories over the watched axes, the recorded single
                of the first primitive included.
            falls (bool):
     """

    sequence: list[str]
    peak_abs_angle: float
    falls: bool





    def to_dict(self) -> dict[str, Any]:
        sequence = self.sequence



        peak_abs_angle = self.peak_abs_angle

        falls = self.falls


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sequence": sequence,
            "peak_abs_angle": peak_abs_angle,
            "falls": falls,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        sequence = cast(list[str], d.pop("sequence"))


        peak_abs_angle = d.pop("peak_abs_angle")

        falls = d.pop("falls")

        search_result = cls(
            sequence=sequence,
            peak_abs_angle=peak_abs_angle,
            falls=falls,
        )

        return search_result

