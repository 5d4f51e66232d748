from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.coverage_falls_alone_item import CoverageFallsAloneItem
  from ..models.coverage_interpolations_item import CoverageInterpolationsItem
  from ..models.coverage_primitives_item import CoveragePrimitivesItem
  from ..models.recording_key_type_0 import RecordingKeyType0
  from ..models.recording_key_type_1 import RecordingKeyType1





T = TypeVar("T", bound="Coverage")



@_attrs_define
class Coverage:
    """ 
        Attributes:
            primitives (list[CoveragePrimitivesItem]): Per primitive, how many `single` and `start_single` iterations are
                recorded, and
                how many of them pass the default fall threshold (1 rad on angle Y) on their own.
            interpolations (list[CoverageInterpolationsItem]): Per ordered pair of distinct primitives, how many
                interpolation iterations are recorded.
            missing (list[RecordingKeyType0 | RecordingKeyType1]): Every key without any recording.
            falls_alone (list[CoverageFallsAloneItem]): Every `single` and `start_single` recording whose angle passes the
                default fall
                threshold, in the library's order, each with the warning its upload answered:
                the paper takes each primitive alone to stand, so these make every sequence
                through their primitive be predicted to fall.
            complete (bool): True when `missing` is empty.
     """

    primitives: list[CoveragePrimitivesItem]
    interpolations: list[CoverageInterpolationsItem]
    missing: list[RecordingKeyType0 | RecordingKeyType1]
    falls_alone: list[CoverageFallsAloneItem]
    complete: bool





    def to_dict(self) -> dict[str, Any]:
        from ..models.coverage_falls_alone_item import CoverageFallsAloneItem # noqa: PLC0415
        from ..models.coverage_interpolations_item import CoverageInterpolationsItem # noqa: PLC0415
        from ..models.coverage_primitives_item import CoveragePrimitivesItem # noqa: PLC0415
        from ..models.recording_key_type_0 import RecordingKeyType0 # noqa: PLC0415
        from ..models.recording_key_type_1 import RecordingKeyType1 # noqa: PLC0415
        primitives = []
        for primitives_item_data in self.primitives:
            primitives_item = primitives_item_data.to_dict()
            primitives.append(primitives_item)



        interpolations = []
        for interpolations_item_data in self.interpolations:
            interpolations_item = interpolations_item_data.to_dict()
            interpolations.append(interpolations_item)



        missing = []
        for missing_item_data in self.missing:
            missing_item: dict[str, Any]
            if isinstance(missing_item_data, RecordingKeyType0):
                missing_item = missing_item_data.to_dict()
            else:
                missing_item = missing_item_data.to_dict()

            missing.append(missing_item)



        falls_alone = []
        for falls_alone_item_data in self.falls_alone:
            falls_alone_item = falls_alone_item_data.to_dict()
            falls_alone.append(falls_alone_item)



        complete = self.complete


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "primitives": primitives,
            "interpolations": interpolations,
            "missing": missing,
            "falls_alone": falls_alone,
            "complete": complete,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.coverage_falls_alone_item import CoverageFallsAloneItem # noqa: PLC0415
        from ..models.coverage_interpolations_item import CoverageInterpolationsItem # noqa: PLC0415
        from ..models.coverage_primitives_item import CoveragePrimitivesItem # noqa: PLC0415
        from ..models.recording_key_type_0 import RecordingKeyType0 # noqa: PLC0415
        from ..models.recording_key_type_1 import RecordingKeyType1 # noqa: PLC0415
        d = dict(src_dict)
        primitives = []
        _primitives = d.pop("primitives")
        for primitives_item_data in (_primitives):
            primitives_item = CoveragePrimitivesItem.from_dict(primitives_item_data)



            primitives.append(primitives_item)


        interpolations = []
        _interpolations = d.pop("interpolations")
        for interpolations_item_data in (_interpolations):
            interpolations_item = CoverageInterpolationsItem.from_dict(interpolations_item_data)



            interpolations.append(interpolations_item)


        missing = []
        _missing = d.pop("missing")
        for missing_item_data in (_missing):
            def _parse_missing_item(data: object) -> RecordingKeyType0 | RecordingKeyType1:
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_recording_key_type_0 = RecordingKeyType0.from_dict(data)



                    return componentsschemas_recording_key_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_recording_key_type_1 = RecordingKeyType1.from_dict(data)



                return componentsschemas_recording_key_type_1

            missing_item = _parse_missing_item(missing_item_data)

            missing.append(missing_item)


        falls_alone = []
        _falls_alone = d.pop("falls_alone")
        for falls_alone_item_data in (_falls_alone):
            falls_alone_item = CoverageFallsAloneItem.from_dict(falls_alone_item_data)



            falls_alone.append(falls_alone_item)


        complete = d.pop("complete")

        coverage = cls(
            primitives=primitives,
            interpolations=interpolations,
            missing=missing,
            falls_alone=falls_alone,
            complete=complete,
        )

        return coverage

