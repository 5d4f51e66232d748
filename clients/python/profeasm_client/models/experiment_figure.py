from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.experiment_figure_kind import ExperimentFigureKind
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="ExperimentFigure")



@_attrs_define
class ExperimentFigure:
    """ A figure of the report, as a link to the plot endpoint that draws it.

        Attributes:
            kind (ExperimentFigureKind): Fig. 2 of a sequence that falls or one that stands, or Fig. 3 of the evaluation.
            href (str):
            sequence (list[str] | Unset): The sequence a Fig. 2 shows.
            fell (bool | Unset): Whether that sequence fell (the majority of its trials).
     """

    kind: ExperimentFigureKind
    href: str
    sequence: list[str] | Unset = UNSET
    fell: bool | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        href = self.href

        sequence: list[str] | Unset = UNSET
        if not isinstance(self.sequence, Unset):
            sequence = self.sequence



        fell = self.fell


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "kind": kind,
            "href": href,
        })
        if sequence is not UNSET:
            field_dict["sequence"] = sequence
        if fell is not UNSET:
            field_dict["fell"] = fell

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = ExperimentFigureKind(d.pop("kind"))




        href = d.pop("href")

        sequence = cast(list[str], d.pop("sequence", UNSET))


        fell = d.pop("fell", UNSET)

        experiment_figure = cls(
            kind=kind,
            href=href,
            sequence=sequence,
            fell=fell,
        )

        return experiment_figure

