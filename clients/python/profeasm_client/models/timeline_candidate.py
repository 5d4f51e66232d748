from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="TimelineCandidate")



@_attrs_define
class TimelineCandidate:
    """ A timeline of a `.xar` file that holds motion.

        Attributes:
            index (int): Its place in document order, what `timeline` takes.
            box_path (str): The names of the boxes around it, outermost first, joined by `/`.
            fps (float | None): Its frames a second as the file gives them; null when absent (25).
            first_frame (int | None): Its first key frame.
            last_frame (int | None): Its last key frame.
            joints (list[str]): The joints its unmuted curves move.
            line (int): Its line in the file.
     """

    index: int
    box_path: str
    fps: float | None
    first_frame: int | None
    last_frame: int | None
    joints: list[str]
    line: int





    def to_dict(self) -> dict[str, Any]:
        index = self.index

        box_path = self.box_path

        fps: float | None
        fps = self.fps

        first_frame: int | None
        first_frame = self.first_frame

        last_frame: int | None
        last_frame = self.last_frame

        joints = self.joints



        line = self.line


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "index": index,
            "box_path": box_path,
            "fps": fps,
            "first_frame": first_frame,
            "last_frame": last_frame,
            "joints": joints,
            "line": line,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        index = d.pop("index")

        box_path = d.pop("box_path")

        def _parse_fps(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        fps = _parse_fps(d.pop("fps"))


        def _parse_first_frame(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        first_frame = _parse_first_frame(d.pop("first_frame"))


        def _parse_last_frame(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        last_frame = _parse_last_frame(d.pop("last_frame"))


        joints = cast(list[str], d.pop("joints"))


        line = d.pop("line")

        timeline_candidate = cls(
            index=index,
            box_path=box_path,
            fps=fps,
            first_frame=first_frame,
            last_frame=last_frame,
            joints=joints,
            line=line,
        )

        return timeline_candidate

