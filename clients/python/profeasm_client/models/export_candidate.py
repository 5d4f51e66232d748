from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="ExportCandidate")



@_attrs_define
class ExportCandidate:
    """ One export of a Choregraphe Python file.

        Attributes:
            index (int): Its place in file order, what `part` takes.
            function (None | str): The function it is in, which `part` also takes.
            line (int): The line of its first `names.append`.
            joints (list[str]): The joints it names.
            duration_s (float): Its last key time.
     """

    index: int
    function: None | str
    line: int
    joints: list[str]
    duration_s: float





    def to_dict(self) -> dict[str, Any]:
        index = self.index

        function: None | str
        function = self.function

        line = self.line

        joints = self.joints



        duration_s = self.duration_s


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "index": index,
            "function": function,
            "line": line,
            "joints": joints,
            "duration_s": duration_s,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        index = d.pop("index")

        def _parse_function(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        function = _parse_function(d.pop("function"))


        line = d.pop("line")

        joints = cast(list[str], d.pop("joints"))


        duration_s = d.pop("duration_s")

        export_candidate = cls(
            index=index,
            function=function,
            line=line,
            joints=joints,
            duration_s=duration_s,
        )

        return export_candidate

