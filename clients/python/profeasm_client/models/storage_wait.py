from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast
import datetime






T = TypeVar("T", bound="StorageWait")



@_attrs_define
class StorageWait:
    """ A running job's store that fails with an error that may pass, tried again.

        Attributes:
            since (datetime.datetime): When the first of the failures in a row happened.
            last_error (str): The last failure, as the database reported it.
            next_attempt_at (datetime.datetime): When the store is tried next.
     """

    since: datetime.datetime
    last_error: str
    next_attempt_at: datetime.datetime





    def to_dict(self) -> dict[str, Any]:
        since = self.since.isoformat()

        last_error = self.last_error

        next_attempt_at = self.next_attempt_at.isoformat()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "since": since,
            "last_error": last_error,
            "next_attempt_at": next_attempt_at,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        since = datetime.datetime.fromisoformat(d.pop("since"))




        last_error = d.pop("last_error")

        next_attempt_at = datetime.datetime.fromisoformat(d.pop("next_attempt_at"))




        storage_wait = cls(
            since=since,
            last_error=last_error,
            next_attempt_at=next_attempt_at,
        )

        return storage_wait

