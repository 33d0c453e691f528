from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="ThrusterAtLimit")



@_attrs_define
class ThrusterAtLimit:
    """ Table A-8/A-9: one thruster at the limit (the allocation that holds the design load there,
    `Configuration::allocation_at_limit`; least-effort where the last row holds with thrust to spare).

        Attributes:
            alive (bool):
            angle_deg (float): Thrust direction, deg (0 ahead, 90 pushing to starboard).
            loss_factor (float): beta_T in that direction (beta_misc, ventilation, skeg, dead flushing).
            name (str):
            power_kw (float):
            thrust_n (float): Effective force, N.
            utilisation (float): Gross thrust over its largest in that direction, 0 to 1.
     """

    alive: bool
    angle_deg: float
    loss_factor: float
    name: str
    power_kw: float
    thrust_n: float
    utilisation: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        alive = self.alive

        angle_deg = self.angle_deg

        loss_factor = self.loss_factor

        name = self.name

        power_kw = self.power_kw

        thrust_n = self.thrust_n

        utilisation = self.utilisation


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "alive": alive,
            "angle_deg": angle_deg,
            "loss_factor": loss_factor,
            "name": name,
            "power_kw": power_kw,
            "thrust_n": thrust_n,
            "utilisation": utilisation,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        alive = d.pop("alive")

        angle_deg = d.pop("angle_deg")

        loss_factor = d.pop("loss_factor")

        name = d.pop("name")

        power_kw = d.pop("power_kw")

        thrust_n = d.pop("thrust_n")

        utilisation = d.pop("utilisation")

        thruster_at_limit = cls(
            alive=alive,
            angle_deg=angle_deg,
            loss_factor=loss_factor,
            name=name,
            power_kw=power_kw,
            thrust_n=thrust_n,
            utilisation=utilisation,
        )


        thruster_at_limit.additional_properties = d
        return thruster_at_limit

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
