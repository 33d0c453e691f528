from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.vessel_revision_vessel import VesselRevisionVessel





T = TypeVar("T", bound="VesselRevision")



@_attrs_define
class VesselRevision:
    """ One stored revision of a vessel.

        Attributes:
            created_at (str):
            name (str):
            revision (int):
            vessel (VesselRevisionVessel): The whole definition (`dpcap vessel show NAME --format json`).
     """

    created_at: str
    name: str
    revision: int
    vessel: VesselRevisionVessel
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.vessel_revision_vessel import VesselRevisionVessel # noqa: PLC0415
        created_at = self.created_at

        name = self.name

        revision = self.revision

        vessel = self.vessel.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "created_at": created_at,
            "name": name,
            "revision": revision,
            "vessel": vessel,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.vessel_revision_vessel import VesselRevisionVessel # noqa: PLC0415
        d = dict(src_dict)
        created_at = d.pop("created_at")

        name = d.pop("name")

        revision = d.pop("revision")

        vessel = VesselRevisionVessel.from_dict(d.pop("vessel"))




        vessel_revision = cls(
            created_at=created_at,
            name=name,
            revision=revision,
            vessel=vessel,
        )


        vessel_revision.additional_properties = d
        return vessel_revision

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
