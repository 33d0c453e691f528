from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="Offsets")



@_attrs_define
class Offsets:
    """ Where the waves and the current come from, relative to the wind (deg, clockwise): 0 and 0 is
    Level 1's collinear weather.

        Attributes:
            current_deg (float):
            waves_deg (float):
     """

    current_deg: float
    waves_deg: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        current_deg = self.current_deg

        waves_deg = self.waves_deg


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "current_deg": current_deg,
            "waves_deg": waves_deg,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        current_deg = d.pop("current_deg")

        waves_deg = d.pop("waves_deg")

        offsets = cls(
            current_deg=current_deg,
            waves_deg=waves_deg,
        )


        offsets.additional_properties = d
        return offsets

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
