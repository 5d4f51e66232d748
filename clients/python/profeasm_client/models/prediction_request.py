from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.prediction_request_missing import PredictionRequestMissing
from ..models.result_field import ResultField
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.generate import Generate
  from ..models.prediction_params import PredictionParams





T = TypeVar("T", bound="PredictionRequest")



@_attrs_define
class PredictionRequest:
    """ Give exactly one of `sequences` and `generate`.

        Attributes:
            sequences (list[list[str]] | Unset): The sequences to predict. None may contain a primitive directly followed by
                itself.
            generate (Generate | Unset): Asks for every sequence that expresses each label exactly once, with one primitive
                per label, where no two neighbours share a label.
            params (PredictionParams | Unset): The tunable constants of the prediction. Absent fields take the paper's
                defaults.
            include_trajectories (bool | Unset): Return the per-sample trajectories as well. This is allowed for at most
                1000 sequences. Default: False.
            missing (PredictionRequestMissing | Unset): What to do when needed recordings are missing. `fail`: answer 422
                `missing-recordings`. `simulate`: queue simulation jobs for them and answer 202.
                 Default: PredictionRequestMissing.FAIL.
            iterations (int | Unset): Only allowed with `missing: simulate` (422 otherwise): how many recordings each
                missing key is filled up to (10 when omitted).
            fields (list[ResultField] | Unset): The keys each result has, and only those (every key when omitted). A planner
                scoring
                many candidates asks for `[falls, p_fall]`. Without `p_fall`, `calibrated`,
                `fall_time_interval_s` and `unsure` the ensemble's other lanes are not predicted,
                so the batch costs what Algorithm 1 alone does. An unknown name is a 400 that lists
                the valid ones; a trajectory key without `include_trajectories` (angle X's without
                `axis: both`) is a 422.
     """

    sequences: list[list[str]] | Unset = UNSET
    generate: Generate | Unset = UNSET
    params: PredictionParams | Unset = UNSET
    include_trajectories: bool | Unset = False
    missing: PredictionRequestMissing | Unset = PredictionRequestMissing.FAIL
    iterations: int | Unset = UNSET
    fields: list[ResultField] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.generate import Generate # noqa: PLC0415
        from ..models.prediction_params import PredictionParams # noqa: PLC0415
        sequences: list[list[str]] | Unset = UNSET
        if not isinstance(self.sequences, Unset):
            sequences = []
            for sequences_item_data in self.sequences:
                sequences_item = sequences_item_data


                sequences.append(sequences_item)



        generate: dict[str, Any] | Unset = UNSET
        if not isinstance(self.generate, Unset):
            generate = self.generate.to_dict()

        params: dict[str, Any] | Unset = UNSET
        if not isinstance(self.params, Unset):
            params = self.params.to_dict()

        include_trajectories = self.include_trajectories

        missing: str | Unset = UNSET
        if not isinstance(self.missing, Unset):
            missing = self.missing.value


        iterations = self.iterations

        fields: list[str] | Unset = UNSET
        if not isinstance(self.fields, Unset):
            fields = []
            for fields_item_data in self.fields:
                fields_item = fields_item_data.value
                fields.append(fields_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if sequences is not UNSET:
            field_dict["sequences"] = sequences
        if generate is not UNSET:
            field_dict["generate"] = generate
        if params is not UNSET:
            field_dict["params"] = params
        if include_trajectories is not UNSET:
            field_dict["include_trajectories"] = include_trajectories
        if missing is not UNSET:
            field_dict["missing"] = missing
        if iterations is not UNSET:
            field_dict["iterations"] = iterations
        if fields is not UNSET:
            field_dict["fields"] = fields

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.generate import Generate # noqa: PLC0415
        from ..models.prediction_params import PredictionParams # noqa: PLC0415
        d = dict(src_dict)
        _sequences = d.pop("sequences", UNSET)
        sequences: list[list[str]] | Unset = UNSET
        if _sequences is not UNSET:
            sequences = []
            for sequences_item_data in _sequences:
                sequences_item = cast(list[str], sequences_item_data)

                sequences.append(sequences_item)


        _generate = d.pop("generate", UNSET)
        generate: Generate | Unset
        if isinstance(_generate,  Unset):
            generate = UNSET
        else:
            generate = Generate.from_dict(_generate)




        _params = d.pop("params", UNSET)
        params: PredictionParams | Unset
        if isinstance(_params,  Unset):
            params = UNSET
        else:
            params = PredictionParams.from_dict(_params)




        include_trajectories = d.pop("include_trajectories", UNSET)

        _missing = d.pop("missing", UNSET)
        missing: PredictionRequestMissing | Unset
        if isinstance(_missing,  Unset):
            missing = UNSET
        else:
            missing = PredictionRequestMissing(_missing)




        iterations = d.pop("iterations", UNSET)

        _fields = d.pop("fields", UNSET)
        fields: list[ResultField] | Unset = UNSET
        if _fields is not UNSET:
            fields = []
            for fields_item_data in _fields:
                fields_item = ResultField(fields_item_data)



                fields.append(fields_item)


        prediction_request = cls(
            sequences=sequences,
            generate=generate,
            params=params,
            include_trajectories=include_trajectories,
            missing=missing,
            iterations=iterations,
            fields=fields,
        )

        return prediction_request

