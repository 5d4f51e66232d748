from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.import_report_format import ImportReportFormat
from typing import cast

if TYPE_CHECKING:
  from ..models.clamp import Clamp





T = TypeVar("T", bound="ImportReport")



@_attrs_define
class ImportReport:
    """ Only in the answer to a file import: what was read and what was changed to fit the
    robot's model.

        Attributes:
            format_ (ImportReportFormat):
            poses (int): Keyframes read from the file.
            clamps (list[Clamp]):
            dropped_joints (list[str]): Joints of the NAO that this model lacks, left out of every keyframe.
     """

    format_: ImportReportFormat
    poses: int
    clamps: list[Clamp]
    dropped_joints: list[str]





    def to_dict(self) -> dict[str, Any]:
        from ..models.clamp import Clamp # noqa: PLC0415
        format_ = self.format_.value

        poses = self.poses

        clamps = []
        for clamps_item_data in self.clamps:
            clamps_item = clamps_item_data.to_dict()
            clamps.append(clamps_item)



        dropped_joints = self.dropped_joints




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "format": format_,
            "poses": poses,
            "clamps": clamps,
            "dropped_joints": dropped_joints,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.clamp import Clamp # noqa: PLC0415
        d = dict(src_dict)
        format_ = ImportReportFormat(d.pop("format"))




        poses = d.pop("poses")

        clamps = []
        _clamps = d.pop("clamps")
        for clamps_item_data in (_clamps):
            clamps_item = Clamp.from_dict(clamps_item_data)



            clamps.append(clamps_item)


        dropped_joints = cast(list[str], d.pop("dropped_joints"))


        import_report = cls(
            format_=format_,
            poses=poses,
            clamps=clamps,
            dropped_joints=dropped_joints,
        )

        return import_report

