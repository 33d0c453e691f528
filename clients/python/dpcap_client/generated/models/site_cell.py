from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="SiteCell")



@_attrs_define
class SiteCell:
    """ One cell as the model reads it (full scale).

        Attributes:
            hs_m (float):
            probability (float): The table's probability (%, over the year).
            tp_s (float):
            wind_mps (float | None | Unset): The 1-hour mean wind at 10 m, m/s (the table's 19.5 m wind brought down).
     """

    hs_m: float
    probability: float
    tp_s: float
    wind_mps: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        hs_m = self.hs_m

        probability = self.probability

        tp_s = self.tp_s

        wind_mps: float | None | Unset
        if isinstance(self.wind_mps, Unset):
            wind_mps = UNSET
        else:
            wind_mps = self.wind_mps


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "hs_m": hs_m,
            "probability": probability,
            "tp_s": tp_s,
        })
        if wind_mps is not UNSET:
            field_dict["wind_mps"] = wind_mps

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        hs_m = d.pop("hs_m")

        probability = d.pop("probability")

        tp_s = d.pop("tp_s")

        def _parse_wind_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        wind_mps = _parse_wind_mps(d.pop("wind_mps", UNSET))


        site_cell = cls(
            hs_m=hs_m,
            probability=probability,
            tp_s=tp_s,
            wind_mps=wind_mps,
        )


        site_cell.additional_properties = d
        return site_cell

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
