from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.switchboard_at_limit import SwitchboardAtLimit
  from ..models.thruster_at_limit import ThrusterAtLimit





T = TypeVar("T", bound="DirectionDetail")



@_attrs_define
class DirectionDetail:
    """ What holds the vessel at the limit in one direction.

        Attributes:
            binding (list[str]): What limits: thrusters at full utilisation, switchboards at their power.
            current_load (list[float]):
            current_mps (float):
            design_load (list[float]):
            direction_deg (float):
            dp_number (int):
            hs_m (float):
            limit_wind_mps (float):
            switchboards (list[SwitchboardAtLimit]):
            thrusters (list[ThrusterAtLimit]):
            tp_s (float):
            wave_load (list[float]):
            wind_load (list[float]): Loads at the limit, (X N, Y N, N N m), body frame; `design` = 1.25 x their sum.
            wind_mps (float): The weather at the limit (Table 2-1 interpolated).
     """

    binding: list[str]
    current_load: list[float]
    current_mps: float
    design_load: list[float]
    direction_deg: float
    dp_number: int
    hs_m: float
    limit_wind_mps: float
    switchboards: list[SwitchboardAtLimit]
    thrusters: list[ThrusterAtLimit]
    tp_s: float
    wave_load: list[float]
    wind_load: list[float]
    wind_mps: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.switchboard_at_limit import SwitchboardAtLimit # noqa: PLC0415
        from ..models.thruster_at_limit import ThrusterAtLimit # noqa: PLC0415
        binding = self.binding



        current_load = self.current_load



        current_mps = self.current_mps

        design_load = self.design_load



        direction_deg = self.direction_deg

        dp_number = self.dp_number

        hs_m = self.hs_m

        limit_wind_mps = self.limit_wind_mps

        switchboards = []
        for switchboards_item_data in self.switchboards:
            switchboards_item = switchboards_item_data.to_dict()
            switchboards.append(switchboards_item)



        thrusters = []
        for thrusters_item_data in self.thrusters:
            thrusters_item = thrusters_item_data.to_dict()
            thrusters.append(thrusters_item)



        tp_s = self.tp_s

        wave_load = self.wave_load



        wind_load = self.wind_load



        wind_mps = self.wind_mps


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "binding": binding,
            "current_load": current_load,
            "current_mps": current_mps,
            "design_load": design_load,
            "direction_deg": direction_deg,
            "dp_number": dp_number,
            "hs_m": hs_m,
            "limit_wind_mps": limit_wind_mps,
            "switchboards": switchboards,
            "thrusters": thrusters,
            "tp_s": tp_s,
            "wave_load": wave_load,
            "wind_load": wind_load,
            "wind_mps": wind_mps,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.switchboard_at_limit import SwitchboardAtLimit # noqa: PLC0415
        from ..models.thruster_at_limit import ThrusterAtLimit # noqa: PLC0415
        d = dict(src_dict)
        binding = cast(list[str], d.pop("binding"))


        current_load = cast(list[float], d.pop("current_load"))


        current_mps = d.pop("current_mps")

        design_load = cast(list[float], d.pop("design_load"))


        direction_deg = d.pop("direction_deg")

        dp_number = d.pop("dp_number")

        hs_m = d.pop("hs_m")

        limit_wind_mps = d.pop("limit_wind_mps")

        switchboards = []
        _switchboards = d.pop("switchboards")
        for switchboards_item_data in (_switchboards):
            switchboards_item = SwitchboardAtLimit.from_dict(switchboards_item_data)



            switchboards.append(switchboards_item)


        thrusters = []
        _thrusters = d.pop("thrusters")
        for thrusters_item_data in (_thrusters):
            thrusters_item = ThrusterAtLimit.from_dict(thrusters_item_data)



            thrusters.append(thrusters_item)


        tp_s = d.pop("tp_s")

        wave_load = cast(list[float], d.pop("wave_load"))


        wind_load = cast(list[float], d.pop("wind_load"))


        wind_mps = d.pop("wind_mps")

        direction_detail = cls(
            binding=binding,
            current_load=current_load,
            current_mps=current_mps,
            design_load=design_load,
            direction_deg=direction_deg,
            dp_number=dp_number,
            hs_m=hs_m,
            limit_wind_mps=limit_wind_mps,
            switchboards=switchboards,
            thrusters=thrusters,
            tp_s=tp_s,
            wave_load=wave_load,
            wind_load=wind_load,
            wind_mps=wind_mps,
        )


        direction_detail.additional_properties = d
        return direction_detail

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
