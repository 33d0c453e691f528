from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="Health")



@_attrs_define
class Health:
    """ The service and its database are up.

        Attributes:
            database (str): `ok`: the SQLite database answered.
            status (str): `ok`
            workers (int): How many workers are live (their zenoh liveliness tokens are up).
            zenoh_id (str): This server's zenoh id.
     """

    database: str
    status: str
    workers: int
    zenoh_id: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        database = self.database

        status = self.status

        workers = self.workers

        zenoh_id = self.zenoh_id


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "database": database,
            "status": status,
            "workers": workers,
            "zenoh_id": zenoh_id,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        database = d.pop("database")

        status = d.pop("status")

        workers = d.pop("workers")

        zenoh_id = d.pop("zenoh_id")

        health = cls(
            database=database,
            status=status,
            workers=workers,
            zenoh_id=zenoh_id,
        )


        health.additional_properties = d
        return health

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
