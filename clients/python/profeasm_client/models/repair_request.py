from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.repair_request_order import RepairRequestOrder
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.prediction_params import PredictionParams





T = TypeVar("T", bound="RepairRequest")



@_attrs_define
class RepairRequest:
    """ 
        Attributes:
            sequence (list[str]): The sequence to repair. It need not fall; it is never among the repairs.
            labels (list[str] | Unset): The label each position expresses (one per primitive of `sequence`, each carried
                by it). By default each primitive's only label.
            order (RepairRequestOrder | Unset):  Default: RepairRequestOrder.ANY.
            k (int | Unset):  Default: 3.
            params (PredictionParams | Unset): The tunable constants of the prediction. Absent fields take the paper's
                defaults.
            max_prefixes (int | Unset):  Default: 100000.
     """

    sequence: list[str]
    labels: list[str] | Unset = UNSET
    order: RepairRequestOrder | Unset = RepairRequestOrder.ANY
    k: int | Unset = 3
    params: PredictionParams | Unset = UNSET
    max_prefixes: int | Unset = 100000





    def to_dict(self) -> dict[str, Any]:
        from ..models.prediction_params import PredictionParams # noqa: PLC0415
        sequence = self.sequence



        labels: list[str] | Unset = UNSET
        if not isinstance(self.labels, Unset):
            labels = self.labels



        order: str | Unset = UNSET
        if not isinstance(self.order, Unset):
            order = self.order.value


        k = self.k

        params: dict[str, Any] | Unset = UNSET
        if not isinstance(self.params, Unset):
            params = self.params.to_dict()

        max_prefixes = self.max_prefixes


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "sequence": sequence,
        })
        if labels is not UNSET:
            field_dict["labels"] = labels
        if order is not UNSET:
            field_dict["order"] = order
        if k is not UNSET:
            field_dict["k"] = k
        if params is not UNSET:
            field_dict["params"] = params
        if max_prefixes is not UNSET:
            field_dict["max_prefixes"] = max_prefixes

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.prediction_params import PredictionParams # noqa: PLC0415
        d = dict(src_dict)
        sequence = cast(list[str], d.pop("sequence"))


        labels = cast(list[str], d.pop("labels", UNSET))


        _order = d.pop("order", UNSET)
        order: RepairRequestOrder | Unset
        if isinstance(_order,  Unset):
            order = UNSET
        else:
            order = RepairRequestOrder(_order)




        k = d.pop("k", UNSET)

        _params = d.pop("params", UNSET)
        params: PredictionParams | Unset
        if isinstance(_params,  Unset):
            params = UNSET
        else:
            params = PredictionParams.from_dict(_params)




        max_prefixes = d.pop("max_prefixes", UNSET)

        repair_request = cls(
            sequence=sequence,
            labels=labels,
            order=order,
            k=k,
            params=params,
            max_prefixes=max_prefixes,
        )

        return repair_request

