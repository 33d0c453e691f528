from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="EnvironmentDoc")



@_attrs_define
class EnvironmentDoc:
    """ 
        Attributes:
            current_mps (float):
            dp_number (int):
            hs_m (float):
            tp_s (float):
            wind_mps (float):
     """

    current_mps: float
    dp_number: int
    hs_m: float
    tp_s: float
    wind_mps: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        current_mps = self.current_mps

        dp_number = self.dp_number

        hs_m = self.hs_m

        tp_s = self.tp_s

        wind_mps = self.wind_mps


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "current_mps": current_mps,
            "dp_number": dp_number,
            "hs_m": hs_m,
            "tp_s": tp_s,
            "wind_mps": wind_mps,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        current_mps = d.pop("current_mps")

        dp_number = d.pop("dp_number")

        hs_m = d.pop("hs_m")

        tp_s = d.pop("tp_s")

        wind_mps = d.pop("wind_mps")

        environment_doc = cls(
            current_mps=current_mps,
            dp_number=dp_number,
            hs_m=hs_m,
            tp_s=tp_s,
            wind_mps=wind_mps,
        )


        environment_doc.additional_properties = d
        return environment_doc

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
