from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="HeadingUtilisation")



@_attrs_define
class HeadingUtilisation:
    """ The utilisation of one condition at one heading (see the module's notes).

        Attributes:
            design_load (list[float]): The design load, body axes (N, N, N m): the environment's times the dynamic factor
                plus
                the external force.
            heading_deg (float): The vessel's heading, deg (nautical).
            pools (list[float]): Per power pool of the condition: power drawn over power available to thrusters.
            thrusters (list[float | None]): Per vessel thruster (null where lost in this condition), 0 to 1.
            utilisation (float | None | Unset): 1 / the largest scale of the design load the thrusters balance; null where
                they cannot
                produce its direction at all.
     """

    design_load: list[float]
    heading_deg: float
    pools: list[float]
    thrusters: list[float | None]
    utilisation: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        design_load = self.design_load



        heading_deg = self.heading_deg

        pools = self.pools



        thrusters = []
        for thrusters_item_data in self.thrusters:
            thrusters_item: float | None
            thrusters_item = thrusters_item_data
            thrusters.append(thrusters_item)



        utilisation: float | None | Unset
        if isinstance(self.utilisation, Unset):
            utilisation = UNSET
        else:
            utilisation = self.utilisation


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "design_load": design_load,
            "heading_deg": heading_deg,
            "pools": pools,
            "thrusters": thrusters,
        })
        if utilisation is not UNSET:
            field_dict["utilisation"] = utilisation

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        design_load = cast(list[float], d.pop("design_load"))


        heading_deg = d.pop("heading_deg")

        pools = cast(list[float], d.pop("pools"))


        thrusters = []
        _thrusters = d.pop("thrusters")
        for thrusters_item_data in (_thrusters):
            def _parse_thrusters_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            thrusters_item = _parse_thrusters_item(thrusters_item_data)

            thrusters.append(thrusters_item)


        def _parse_utilisation(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        utilisation = _parse_utilisation(d.pop("utilisation", UNSET))


        heading_utilisation = cls(
            design_load=design_load,
            heading_deg=heading_deg,
            pools=pools,
            thrusters=thrusters,
            utilisation=utilisation,
        )


        heading_utilisation.additional_properties = d
        return heading_utilisation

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
