from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.effective_params import EffectiveParams
  from ..models.prediction_result import PredictionResult





T = TypeVar("T", bound="PredictionResponse")



@_attrs_define
class PredictionResponse:
    """ 
        Attributes:
            results (list[PredictionResult]): One result per sequence, in request order (enumeration order for `generate`).
            params (EffectiveParams): The parameters the prediction ran with, with the defaults filled in.
     """

    results: list[PredictionResult]
    params: EffectiveParams





    def to_dict(self) -> dict[str, Any]:
        from ..models.effective_params import EffectiveParams # noqa: PLC0415
        from ..models.prediction_result import PredictionResult # noqa: PLC0415
        results = []
        for results_item_data in self.results:
            results_item = results_item_data.to_dict()
            results.append(results_item)



        params = self.params.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "results": results,
            "params": params,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.effective_params import EffectiveParams # noqa: PLC0415
        from ..models.prediction_result import PredictionResult # noqa: PLC0415
        d = dict(src_dict)
        results = []
        _results = d.pop("results")
        for results_item_data in (_results):
            results_item = PredictionResult.from_dict(results_item_data)



            results.append(results_item)


        params = EffectiveParams.from_dict(d.pop("params"))




        prediction_response = cls(
            results=results,
            params=params,
        )

        return prediction_response

