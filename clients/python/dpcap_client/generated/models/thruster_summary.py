from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.actuator_type import ActuatorType
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="ThrusterSummary")



@_attrs_define
class ThrusterSummary:
    """ Table A-3/A-6 per thruster.

        Attributes:
            actuator_type (ActuatorType): Actuator type of Table A-3 (Table 3-1 rows).
            diameter (float):
            effective_thrust_n (float): T_nom x beta_misc, N.
            forbidden_sectors_deg (list[list[float]]): Intact forbidden sectors of the thrust direction, [from, to] deg
                (clockwise from ahead,
                90 = pushing to starboard).
            from_maker (bool): `max_thrust` given: the maker's figure, not the formula.
            name (str):
            nominal_thrust_astern_n (float):
            nominal_thrust_n (float): T_nom ahead, N (the maker's `max_thrust` when given).
            switchboards (list[str]):
            x (float):
            y (float):
            power_kw (float | None | Unset):
            z (float | None | Unset):
     """

    actuator_type: ActuatorType
    diameter: float
    effective_thrust_n: float
    forbidden_sectors_deg: list[list[float]]
    from_maker: bool
    name: str
    nominal_thrust_astern_n: float
    nominal_thrust_n: float
    switchboards: list[str]
    x: float
    y: float
    power_kw: float | None | Unset = UNSET
    z: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        actuator_type = self.actuator_type.value

        diameter = self.diameter

        effective_thrust_n = self.effective_thrust_n

        forbidden_sectors_deg = []
        for forbidden_sectors_deg_item_data in self.forbidden_sectors_deg:
            forbidden_sectors_deg_item = forbidden_sectors_deg_item_data


            forbidden_sectors_deg.append(forbidden_sectors_deg_item)



        from_maker = self.from_maker

        name = self.name

        nominal_thrust_astern_n = self.nominal_thrust_astern_n

        nominal_thrust_n = self.nominal_thrust_n

        switchboards = self.switchboards



        x = self.x

        y = self.y

        power_kw: float | None | Unset
        if isinstance(self.power_kw, Unset):
            power_kw = UNSET
        else:
            power_kw = self.power_kw

        z: float | None | Unset
        if isinstance(self.z, Unset):
            z = UNSET
        else:
            z = self.z


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "actuator_type": actuator_type,
            "diameter": diameter,
            "effective_thrust_n": effective_thrust_n,
            "forbidden_sectors_deg": forbidden_sectors_deg,
            "from_maker": from_maker,
            "name": name,
            "nominal_thrust_astern_n": nominal_thrust_astern_n,
            "nominal_thrust_n": nominal_thrust_n,
            "switchboards": switchboards,
            "x": x,
            "y": y,
        })
        if power_kw is not UNSET:
            field_dict["power_kw"] = power_kw
        if z is not UNSET:
            field_dict["z"] = z

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        actuator_type = ActuatorType(d.pop("actuator_type"))




        diameter = d.pop("diameter")

        effective_thrust_n = d.pop("effective_thrust_n")

        forbidden_sectors_deg = []
        _forbidden_sectors_deg = d.pop("forbidden_sectors_deg")
        for forbidden_sectors_deg_item_data in (_forbidden_sectors_deg):
            forbidden_sectors_deg_item = cast(list[float], forbidden_sectors_deg_item_data)

            forbidden_sectors_deg.append(forbidden_sectors_deg_item)


        from_maker = d.pop("from_maker")

        name = d.pop("name")

        nominal_thrust_astern_n = d.pop("nominal_thrust_astern_n")

        nominal_thrust_n = d.pop("nominal_thrust_n")

        switchboards = cast(list[str], d.pop("switchboards"))


        x = d.pop("x")

        y = d.pop("y")

        def _parse_power_kw(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        power_kw = _parse_power_kw(d.pop("power_kw", UNSET))


        def _parse_z(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        z = _parse_z(d.pop("z", UNSET))


        thruster_summary = cls(
            actuator_type=actuator_type,
            diameter=diameter,
            effective_thrust_n=effective_thrust_n,
            forbidden_sectors_deg=forbidden_sectors_deg,
            from_maker=from_maker,
            name=name,
            nominal_thrust_astern_n=nominal_thrust_astern_n,
            nominal_thrust_n=nominal_thrust_n,
            switchboards=switchboards,
            x=x,
            y=y,
            power_kw=power_kw,
            z=z,
        )


        thruster_summary.additional_properties = d
        return thruster_summary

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
