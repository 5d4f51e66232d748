from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="Readiness")



@_attrs_define
class Readiness:
    """ 
        Attributes:
            ready (bool): Every check below passed.
            database_writable (bool):
            migrations_current (bool):
            workers_alive (int):
            workers_started (int):
     """

    ready: bool
    database_writable: bool
    migrations_current: bool
    workers_alive: int
    workers_started: int





    def to_dict(self) -> dict[str, Any]:
        ready = self.ready

        database_writable = self.database_writable

        migrations_current = self.migrations_current

        workers_alive = self.workers_alive

        workers_started = self.workers_started


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "ready": ready,
            "database_writable": database_writable,
            "migrations_current": migrations_current,
            "workers_alive": workers_alive,
            "workers_started": workers_started,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        ready = d.pop("ready")

        database_writable = d.pop("database_writable")

        migrations_current = d.pop("migrations_current")

        workers_alive = d.pop("workers_alive")

        workers_started = d.pop("workers_started")

        readiness = cls(
            ready=ready,
            database_writable=database_writable,
            migrations_current=migrations_current,
            workers_alive=workers_alive,
            workers_started=workers_started,
        )

        return readiness

