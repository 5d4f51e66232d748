from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.generate_order import GenerateOrder
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Generate")



@_attrs_define
class Generate:
    """ Asks for every sequence that expresses each label exactly once, with one primitive
    per label, where no two neighbours share a label.

        Attributes:
            labels (list[str]): Distinct labels, each carried by at least one primitive. At most 12 with
                `order: any` and 64 with `order: fixed`.
            order (GenerateOrder | Unset): `any`: the labels in every order. `fixed`: only in the given order. Default:
                GenerateOrder.ANY.
     """

    labels: list[str]
    order: GenerateOrder | Unset = GenerateOrder.ANY





    def to_dict(self) -> dict[str, Any]:
        labels = self.labels



        order: str | Unset = UNSET
        if not isinstance(self.order, Unset):
            order = self.order.value



        field_dict: dict[str, Any] = {}

        field_dict.update({
            "labels": labels,
        })
        if order is not UNSET:
            field_dict["order"] = order

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        labels = cast(list[str], d.pop("labels"))


        _order = d.pop("order", UNSET)
        order: GenerateOrder | Unset
        if isinstance(_order,  Unset):
            order = UNSET
        else:
            order = GenerateOrder(_order)




        generate = cls(
            labels=labels,
            order=order,
        )

        return generate

