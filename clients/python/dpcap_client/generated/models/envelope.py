from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.heading_utilisation import HeadingUtilisation





T = TypeVar("T", bound="Envelope")



@_attrs_define
class Envelope:
    """ One condition's utilisation at every heading of one weather state (IMCA M 140's envelope),
    its best heading and its safe sectors.

        Attributes:
            headings (list[HeadingUtilisation]):
            safe_sectors_deg (list[list[float]]): Runs of consecutive headings (first, last, deg) whose utilisation is at
                most the limit.
            best_heading_deg (float | None | Unset): The least utilised heading (deg) and its utilisation; null where no
                heading can hold
                the load's direction.
            best_utilisation (float | None | Unset):
            group (None | str | Unset): `None` intact, else the redundancy group lost.
     """

    headings: list[HeadingUtilisation]
    safe_sectors_deg: list[list[float]]
    best_heading_deg: float | None | Unset = UNSET
    best_utilisation: float | None | Unset = UNSET
    group: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.heading_utilisation import HeadingUtilisation # noqa: PLC0415
        headings = []
        for headings_item_data in self.headings:
            headings_item = headings_item_data.to_dict()
            headings.append(headings_item)



        safe_sectors_deg = []
        for safe_sectors_deg_item_data in self.safe_sectors_deg:
            safe_sectors_deg_item = safe_sectors_deg_item_data


            safe_sectors_deg.append(safe_sectors_deg_item)



        best_heading_deg: float | None | Unset
        if isinstance(self.best_heading_deg, Unset):
            best_heading_deg = UNSET
        else:
            best_heading_deg = self.best_heading_deg

        best_utilisation: float | None | Unset
        if isinstance(self.best_utilisation, Unset):
            best_utilisation = UNSET
        else:
            best_utilisation = self.best_utilisation

        group: None | str | Unset
        if isinstance(self.group, Unset):
            group = UNSET
        else:
            group = self.group


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "headings": headings,
            "safe_sectors_deg": safe_sectors_deg,
        })
        if best_heading_deg is not UNSET:
            field_dict["best_heading_deg"] = best_heading_deg
        if best_utilisation is not UNSET:
            field_dict["best_utilisation"] = best_utilisation
        if group is not UNSET:
            field_dict["group"] = group

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.heading_utilisation import HeadingUtilisation # noqa: PLC0415
        d = dict(src_dict)
        headings = []
        _headings = d.pop("headings")
        for headings_item_data in (_headings):
            headings_item = HeadingUtilisation.from_dict(headings_item_data)



            headings.append(headings_item)


        safe_sectors_deg = []
        _safe_sectors_deg = d.pop("safe_sectors_deg")
        for safe_sectors_deg_item_data in (_safe_sectors_deg):
            safe_sectors_deg_item = cast(list[float], safe_sectors_deg_item_data)

            safe_sectors_deg.append(safe_sectors_deg_item)


        def _parse_best_heading_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        best_heading_deg = _parse_best_heading_deg(d.pop("best_heading_deg", UNSET))


        def _parse_best_utilisation(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        best_utilisation = _parse_best_utilisation(d.pop("best_utilisation", UNSET))


        def _parse_group(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        group = _parse_group(d.pop("group", UNSET))


        envelope = cls(
            headings=headings,
            safe_sectors_deg=safe_sectors_deg,
            best_heading_deg=best_heading_deg,
            best_utilisation=best_utilisation,
            group=group,
        )


        envelope.additional_properties = d
        return envelope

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
