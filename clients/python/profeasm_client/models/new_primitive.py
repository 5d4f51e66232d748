from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.keyframe import Keyframe





T = TypeVar("T", bound="NewPrimitive")



@_attrs_define
class NewPrimitive:
    """ 
        Attributes:
            name (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            labels (list[str] | Unset): Up to 32 distinct labels. Each is 1 to 64 characters, without leading or
                trailing whitespace.
            keyframes (list[Keyframe] | None | Unset): Omit (or give null) for a primitive known only through its
                recordings.
     """

    name: str
    labels: list[str] | Unset = UNSET
    keyframes: list[Keyframe] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.keyframe import Keyframe # noqa: PLC0415
        name = self.name

        labels: list[str] | Unset = UNSET
        if not isinstance(self.labels, Unset):
            labels = self.labels



        keyframes: list[dict[str, Any]] | None | Unset
        if isinstance(self.keyframes, Unset):
            keyframes = UNSET
        elif isinstance(self.keyframes, list):
            keyframes = []
            for keyframes_type_0_item_data in self.keyframes:
                keyframes_type_0_item = keyframes_type_0_item_data.to_dict()
                keyframes.append(keyframes_type_0_item)


        else:
            keyframes = self.keyframes


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "name": name,
        })
        if labels is not UNSET:
            field_dict["labels"] = labels
        if keyframes is not UNSET:
            field_dict["keyframes"] = keyframes

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.keyframe import Keyframe # noqa: PLC0415
        d = dict(src_dict)
        name = d.pop("name")

        labels = cast(list[str], d.pop("labels", UNSET))


        def _parse_keyframes(data: object) -> list[Keyframe] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                keyframes_type_0 = []
                _keyframes_type_0 = data
                for keyframes_type_0_item_data in (_keyframes_type_0):
                    keyframes_type_0_item = Keyframe.from_dict(keyframes_type_0_item_data)



                    keyframes_type_0.append(keyframes_type_0_item)

                return keyframes_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[Keyframe] | None | Unset, data)

        keyframes = _parse_keyframes(d.pop("keyframes", UNSET))


        new_primitive = cls(
            name=name,
            labels=labels,
            keyframes=keyframes,
        )

        return new_primitive

