from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="VesselSummary")



@_attrs_define
class VesselSummary:
    """ A vessel's newest revision, in brief.

        Attributes:
            created_at (str):
            description (str):
            name (str):
            revision (int):
            simulatable (bool): Whether it has the time-domain data (sweeps and scenarios); every vessel with the Level 1
                data has a Level 1 capability either way.
            thrusters (int): How many thrusters it has.
     """

    created_at: str
    description: str
    name: str
    revision: int
    simulatable: bool
    thrusters: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        created_at = self.created_at

        description = self.description

        name = self.name

        revision = self.revision

        simulatable = self.simulatable

        thrusters = self.thrusters


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "created_at": created_at,
            "description": description,
            "name": name,
            "revision": revision,
            "simulatable": simulatable,
            "thrusters": thrusters,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        created_at = d.pop("created_at")

        description = d.pop("description")

        name = d.pop("name")

        revision = d.pop("revision")

        simulatable = d.pop("simulatable")

        thrusters = d.pop("thrusters")

        vessel_summary = cls(
            created_at=created_at,
            description=description,
            name=name,
            revision=revision,
            simulatable=simulatable,
            thrusters=thrusters,
        )


        vessel_summary.additional_properties = d
        return vessel_summary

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
