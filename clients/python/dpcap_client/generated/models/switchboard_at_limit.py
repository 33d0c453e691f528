from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="SwitchboardAtLimit")



@_attrs_define
class SwitchboardAtLimit:
    """ Table A-10: one power pool (switchboards joined by closed bus-ties) at the limit.

        Attributes:
            available_kw (float): kW for thrusters (generated less the 10 % reserve of electrical power)
            name (str):
            power_kw (float):
            utilisation (float):
     """

    available_kw: float
    name: str
    power_kw: float
    utilisation: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        available_kw = self.available_kw

        name = self.name

        power_kw = self.power_kw

        utilisation = self.utilisation


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "available_kw": available_kw,
            "name": name,
            "power_kw": power_kw,
            "utilisation": utilisation,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        available_kw = d.pop("available_kw")

        name = d.pop("name")

        power_kw = d.pop("power_kw")

        utilisation = d.pop("utilisation")

        switchboard_at_limit = cls(
            available_kw=available_kw,
            name=name,
            power_kw=power_kw,
            utilisation=utilisation,
        )


        switchboard_at_limit.additional_properties = d
        return switchboard_at_limit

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
