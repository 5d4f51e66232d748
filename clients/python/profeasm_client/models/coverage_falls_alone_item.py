from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.coverage_falls_alone_item_kind import CoverageFallsAloneItemKind






T = TypeVar("T", bound="CoverageFallsAloneItem")



@_attrs_define
class CoverageFallsAloneItem:
    """ 
        Attributes:
            id (int):
            kind (CoverageFallsAloneItemKind):
            primitive (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            warning (str):
     """

    id: int
    kind: CoverageFallsAloneItemKind
    primitive: str
    warning: str





    def to_dict(self) -> dict[str, Any]:
        id = self.id

        kind = self.kind.value

        primitive = self.primitive

        warning = self.warning


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "id": id,
            "kind": kind,
            "primitive": primitive,
            "warning": warning,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        id = d.pop("id")

        kind = CoverageFallsAloneItemKind(d.pop("kind"))




        primitive = d.pop("primitive")

        warning = d.pop("warning")

        coverage_falls_alone_item = cls(
            id=id,
            kind=kind,
            primitive=primitive,
            warning=warning,
        )

        return coverage_falls_alone_item

