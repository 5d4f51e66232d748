from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.search_request_order import SearchRequestOrder
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.prediction_params import PredictionParams





T = TypeVar("T", bound="SearchRequest")



@_attrs_define
class SearchRequest:
    """ 
        Attributes:
            labels (list[str]): Distinct labels, each carried by at least one primitive that is not excluded. At
                most 12 with `order: any` and 64 with `order: fixed`.
            order (SearchRequestOrder | Unset): `any`: the labels in every order. `fixed`: only in the given order. Default:
                SearchRequestOrder.ANY.
            k (int | Unset): How many sequences to return at most. Default: 10.
            params (PredictionParams | Unset): The tunable constants of the prediction. Absent fields take the paper's
                defaults.
            exclude_primitives (list[str] | Unset): Primitives no candidate may use.
            max_prefixes (int | Unset): The most prefixes the search may predict before answering with what it found.
                Default: 1000000.
     """

    labels: list[str]
    order: SearchRequestOrder | Unset = SearchRequestOrder.ANY
    k: int | Unset = 10
    params: PredictionParams | Unset = UNSET
    exclude_primitives: list[str] | Unset = UNSET
    max_prefixes: int | Unset = 1000000





    def to_dict(self) -> dict[str, Any]:
        from ..models.prediction_params import PredictionParams # noqa: PLC0415
        labels = self.labels



        order: str | Unset = UNSET
        if not isinstance(self.order, Unset):
            order = self.order.value


        k = self.k

        params: dict[str, Any] | Unset = UNSET
        if not isinstance(self.params, Unset):
            params = self.params.to_dict()

        exclude_primitives: list[str] | Unset = UNSET
        if not isinstance(self.exclude_primitives, Unset):
            exclude_primitives = self.exclude_primitives



        max_prefixes = self.max_prefixes


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "labels": labels,
        })
        if order is not UNSET:
            field_dict["order"] = order
        if k is not UNSET:
            field_dict["k"] = k
        if params is not UNSET:
            field_dict["params"] = params
        if exclude_primitives is not UNSET:
            field_dict["exclude_primitives"] = exclude_primitives
        if max_prefixes is not UNSET:
            field_dict["max_prefixes"] = max_prefixes

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.prediction_params import PredictionParams # noqa: PLC0415
        d = dict(src_dict)
        labels = cast(list[str], d.pop("labels"))


        _order = d.pop("order", UNSET)
        order: SearchRequestOrder | Unset
        if isinstance(_order,  Unset):
            order = UNSET
        else:
            order = SearchRequestOrder(_order)




        k = d.pop("k", UNSET)

        _params = d.pop("params", UNSET)
        params: PredictionParams | Unset
        if isinstance(_params,  Unset):
            params = UNSET
        else:
            params = PredictionParams.from_dict(_params)




        exclude_primitives = cast(list[str], d.pop("exclude_primitives", UNSET))


        max_prefixes = d.pop("max_prefixes", UNSET)

        search_request = cls(
            labels=labels,
            order=order,
            k=k,
            params=params,
            exclude_primitives=exclude_primitives,
            max_prefixes=max_prefixes,
        )

        return search_request

