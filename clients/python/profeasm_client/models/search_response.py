from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.effective_params import EffectiveParams
  from ..models.search_result import SearchResult





T = TypeVar("T", bound="SearchResponse")



@_attrs_define
class SearchResponse:
    """ 
        Attributes:
            results (list[SearchResult]): At most `k` candidates that do not fall, lowest peak first.
            candidates (int): How many candidates the task has (saturating at 2^64 − 1).
            explored (int): How many prefixes the search predicted.
            exhausted (bool): Whether the search finished, so that `results` are exactly the best (or every
                candidate that does not fall, when fewer than `k`). False when `max_prefixes`
                stopped it first.
            max_prefixes (int): The budget the search ran with.
            params (EffectiveParams): The parameters the prediction ran with, with the defaults filled in.
     """

    results: list[SearchResult]
    candidates: int
    explored: int
    exhausted: bool
    max_prefixes: int
    params: EffectiveParams





    def to_dict(self) -> dict[str, Any]:
        from ..models.effective_params import EffectiveParams # noqa: PLC0415
        from ..models.search_result import SearchResult # noqa: PLC0415
        results = []
        for results_item_data in self.results:
            results_item = results_item_data.to_dict()
            results.append(results_item)



        candidates = self.candidates

        explored = self.explored

        exhausted = self.exhausted

        max_prefixes = self.max_prefixes

        params = self.params.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "results": results,
            "candidates": candidates,
            "explored": explored,
            "exhausted": exhausted,
            "max_prefixes": max_prefixes,
            "params": params,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.effective_params import EffectiveParams # noqa: PLC0415
        from ..models.search_result import SearchResult # noqa: PLC0415
        d = dict(src_dict)
        results = []
        _results = d.pop("results")
        for results_item_data in (_results):
            results_item = SearchResult.from_dict(results_item_data)



            results.append(results_item)


        candidates = d.pop("candidates")

        explored = d.pop("explored")

        exhausted = d.pop("exhausted")

        max_prefixes = d.pop("max_prefixes")

        params = EffectiveParams.from_dict(d.pop("params"))




        search_response = cls(
            results=results,
            candidates=candidates,
            explored=explored,
            exhausted=exhausted,
            max_prefixes=max_prefixes,
            params=params,
        )

        return search_response

