from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
import datetime

if TYPE_CHECKING:
  from ..models.import_report import ImportReport
  from ..models.keyframe import Keyframe





T = TypeVar("T", bound="Primitive")



@_attrs_define
class Primitive:
    """ 
        Attributes:
            name (str): A robot or primitive name, 1 to 64 characters of A-Z, a-z, 0-9, '_' and '-'.
            labels (list[str]):
            keyframes (list[Keyframe] | None): Null for a primitive known only through its recordings.
            created_at (datetime.datetime): UTC with millisecond precision, such as 2024-05-01T12:34:56.789Z.
            import_ (ImportReport | Unset): Only in the answer to a file import: what was read and what was changed to fit
                the
                robot's model.
     """

    name: str
    labels: list[str]
    keyframes: list[Keyframe] | None
    created_at: datetime.datetime
    import_: ImportReport | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.import_report import ImportReport # noqa: PLC0415
        from ..models.keyframe import Keyframe # noqa: PLC0415
        name = self.name

        labels = self.labels



        keyframes: list[dict[str, Any]] | None
        if isinstance(self.keyframes, list):
            keyframes = []
            for keyframes_type_0_item_data in self.keyframes:
                keyframes_type_0_item = keyframes_type_0_item_data.to_dict()
                keyframes.append(keyframes_type_0_item)


        else:
            keyframes = self.keyframes

        created_at = self.created_at.isoformat()

        import_: dict[str, Any] | Unset = UNSET
        if not isinstance(self.import_, Unset):
            import_ = self.import_.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "name": name,
            "labels": labels,
            "keyframes": keyframes,
            "created_at": created_at,
        })
        if import_ is not UNSET:
            field_dict["import"] = import_

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.import_report import ImportReport # noqa: PLC0415
        from ..models.keyframe import Keyframe # noqa: PLC0415
        d = dict(src_dict)
        name = d.pop("name")

        labels = cast(list[str], d.pop("labels"))


        def _parse_keyframes(data: object) -> list[Keyframe] | None:
            if data is None:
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
            return cast(list[Keyframe] | None, data)

        keyframes = _parse_keyframes(d.pop("keyframes"))


        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        _import_ = d.pop("import", UNSET)
        import_: ImportReport | Unset
        if isinstance(_import_,  Unset):
            import_ = UNSET
        else:
            import_ = ImportReport.from_dict(_import_)




        primitive = cls(
            name=name,
            labels=labels,
            keyframes=keyframes,
            created_at=created_at,
            import_=import_,
        )

        return primitive

