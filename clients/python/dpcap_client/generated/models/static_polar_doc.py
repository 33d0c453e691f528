from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="StaticPolarDoc")



@_attrs_define
class StaticPolarDoc:
    """ The static polar of a revision.

        Attributes:
            directions_deg (list[float]):
            limit_wind_kn (list[float | None]): Limit mean wind speed per direction, kn (null where even calm is too much).
            limit_wind_mps (list[float | None]):
            revision (int):
            vessel (str):
     """

    directions_deg: list[float]
    limit_wind_kn: list[float | None]
    limit_wind_mps: list[float | None]
    revision: int
    vessel: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        directions_deg = self.directions_deg



        limit_wind_kn = []
        for limit_wind_kn_item_data in self.limit_wind_kn:
            limit_wind_kn_item: float | None
            limit_wind_kn_item = limit_wind_kn_item_data
            limit_wind_kn.append(limit_wind_kn_item)



        limit_wind_mps = []
        for limit_wind_mps_item_data in self.limit_wind_mps:
            limit_wind_mps_item: float | None
            limit_wind_mps_item = limit_wind_mps_item_data
            limit_wind_mps.append(limit_wind_mps_item)



        revision = self.revision

        vessel = self.vessel


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "directions_deg": directions_deg,
            "limit_wind_kn": limit_wind_kn,
            "limit_wind_mps": limit_wind_mps,
            "revision": revision,
            "vessel": vessel,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        directions_deg = cast(list[float], d.pop("directions_deg"))


        limit_wind_kn = []
        _limit_wind_kn = d.pop("limit_wind_kn")
        for limit_wind_kn_item_data in (_limit_wind_kn):
            def _parse_limit_wind_kn_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            limit_wind_kn_item = _parse_limit_wind_kn_item(limit_wind_kn_item_data)

            limit_wind_kn.append(limit_wind_kn_item)


        limit_wind_mps = []
        _limit_wind_mps = d.pop("limit_wind_mps")
        for limit_wind_mps_item_data in (_limit_wind_mps):
            def _parse_limit_wind_mps_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            limit_wind_mps_item = _parse_limit_wind_mps_item(limit_wind_mps_item_data)

            limit_wind_mps.append(limit_wind_mps_item)


        revision = d.pop("revision")

        vessel = d.pop("vessel")

        static_polar_doc = cls(
            directions_deg=directions_deg,
            limit_wind_kn=limit_wind_kn,
            limit_wind_mps=limit_wind_mps,
            revision=revision,
            vessel=vessel,
        )


        static_polar_doc.additional_properties = d
        return static_polar_doc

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
