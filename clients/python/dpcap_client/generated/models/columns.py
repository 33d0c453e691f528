from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Columns")



@_attrs_define
class Columns:
    """ Where each quantity is read from.

        Attributes:
            hs (str):
            time (str):
            tp (str):
            wave_direction (str):
            wind_direction (str):
            wind_speed (str):
            current (list[str] | None | Unset): The current's speed and direction columns, if the file has them.
            wind_components (list[str] | None | Unset): The wind's eastward and northward components (m/s) instead of its
                speed and direction
                (ERA5's `u10`, `v10`): the direction they give is where the wind comes FROM.
     """

    hs: str
    time: str
    tp: str
    wave_direction: str
    wind_direction: str
    wind_speed: str
    current: list[str] | None | Unset = UNSET
    wind_components: list[str] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        hs = self.hs

        time = self.time

        tp = self.tp

        wave_direction = self.wave_direction

        wind_direction = self.wind_direction

        wind_speed = self.wind_speed

        current: list[str] | None | Unset
        if isinstance(self.current, Unset):
            current = UNSET
        elif isinstance(self.current, list):
            current = self.current


        else:
            current = self.current

        wind_components: list[str] | None | Unset
        if isinstance(self.wind_components, Unset):
            wind_components = UNSET
        elif isinstance(self.wind_components, list):
            wind_components = self.wind_components


        else:
            wind_components = self.wind_components


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "hs": hs,
            "time": time,
            "tp": tp,
            "wave_direction": wave_direction,
            "wind_direction": wind_direction,
            "wind_speed": wind_speed,
        })
        if current is not UNSET:
            field_dict["current"] = current
        if wind_components is not UNSET:
            field_dict["wind_components"] = wind_components

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        hs = d.pop("hs")

        time = d.pop("time")

        tp = d.pop("tp")

        wave_direction = d.pop("wave_direction")

        wind_direction = d.pop("wind_direction")

        wind_speed = d.pop("wind_speed")

        def _parse_current(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                current_type_0 = cast(list[str], data)

                return current_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        current = _parse_current(d.pop("current", UNSET))


        def _parse_wind_components(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                wind_components_type_0 = cast(list[str], data)

                return wind_components_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        wind_components = _parse_wind_components(d.pop("wind_components", UNSET))


        columns = cls(
            hs=hs,
            time=time,
            tp=tp,
            wave_direction=wave_direction,
            wind_direction=wind_direction,
            wind_speed=wind_speed,
            current=current,
            wind_components=wind_components,
        )


        columns.additional_properties = d
        return columns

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
