from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="WeatherInput")



@_attrs_define
class WeatherInput:
    """ A weather state as a person gives one: directions in deg (FROM, nautical), the waves' and the
    current's the wind's where not given. The command line's `dpcap utilisation` and the API's
    `/utilisation` take it; their answers echo it resolved.

        Attributes:
            current_mps (float):
            hs_m (float):
            tp_s (float):
            wind_from_deg (float):
            wind_mps (float):
            current_from_deg (float | None | Unset):
            waves_from_deg (float | None | Unset):
     """

    current_mps: float
    hs_m: float
    tp_s: float
    wind_from_deg: float
    wind_mps: float
    current_from_deg: float | None | Unset = UNSET
    waves_from_deg: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        current_mps = self.current_mps

        hs_m = self.hs_m

        tp_s = self.tp_s

        wind_from_deg = self.wind_from_deg

        wind_mps = self.wind_mps

        current_from_deg: float | None | Unset
        if isinstance(self.current_from_deg, Unset):
            current_from_deg = UNSET
        else:
            current_from_deg = self.current_from_deg

        waves_from_deg: float | None | Unset
        if isinstance(self.waves_from_deg, Unset):
            waves_from_deg = UNSET
        else:
            waves_from_deg = self.waves_from_deg


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "current_mps": current_mps,
            "hs_m": hs_m,
            "tp_s": tp_s,
            "wind_from_deg": wind_from_deg,
            "wind_mps": wind_mps,
        })
        if current_from_deg is not UNSET:
            field_dict["current_from_deg"] = current_from_deg
        if waves_from_deg is not UNSET:
            field_dict["waves_from_deg"] = waves_from_deg

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        current_mps = d.pop("current_mps")

        hs_m = d.pop("hs_m")

        tp_s = d.pop("tp_s")

        wind_from_deg = d.pop("wind_from_deg")

        wind_mps = d.pop("wind_mps")

        def _parse_current_from_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        current_from_deg = _parse_current_from_deg(d.pop("current_from_deg", UNSET))


        def _parse_waves_from_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        waves_from_deg = _parse_waves_from_deg(d.pop("waves_from_deg", UNSET))


        weather_input = cls(
            current_mps=current_mps,
            hs_m=hs_m,
            tp_s=tp_s,
            wind_from_deg=wind_from_deg,
            wind_mps=wind_mps,
            current_from_deg=current_from_deg,
            waves_from_deg=waves_from_deg,
        )


        weather_input.additional_properties = d
        return weather_input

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
