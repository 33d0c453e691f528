from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="HullSummary")



@_attrs_define
class HullSummary:
    """ Table A-2 as used.

        Attributes:
            beam (float):
            bow_angle_rad (float):
            c_wl_aft (float):
            current_frontal_area (float):
            current_lateral_area (float):
            current_x_lateral (float):
            draft (float):
            loa (float):
            los (float):
            lpp (float):
            rho_air (float):
            rho_water (float):
            skegs (list[list[float]]):
            wind_frontal_area (float):
            wind_lateral_area (float):
            wind_x_lateral (float):
            x_los (float):
     """

    beam: float
    bow_angle_rad: float
    c_wl_aft: float
    current_frontal_area: float
    current_lateral_area: float
    current_x_lateral: float
    draft: float
    loa: float
    los: float
    lpp: float
    rho_air: float
    rho_water: float
    skegs: list[list[float]]
    wind_frontal_area: float
    wind_lateral_area: float
    wind_x_lateral: float
    x_los: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        beam = self.beam

        bow_angle_rad = self.bow_angle_rad

        c_wl_aft = self.c_wl_aft

        current_frontal_area = self.current_frontal_area

        current_lateral_area = self.current_lateral_area

        current_x_lateral = self.current_x_lateral

        draft = self.draft

        loa = self.loa

        los = self.los

        lpp = self.lpp

        rho_air = self.rho_air

        rho_water = self.rho_water

        skegs = []
        for skegs_item_data in self.skegs:
            skegs_item = skegs_item_data


            skegs.append(skegs_item)



        wind_frontal_area = self.wind_frontal_area

        wind_lateral_area = self.wind_lateral_area

        wind_x_lateral = self.wind_x_lateral

        x_los = self.x_los


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "beam": beam,
            "bow_angle_rad": bow_angle_rad,
            "c_wl_aft": c_wl_aft,
            "current_frontal_area": current_frontal_area,
            "current_lateral_area": current_lateral_area,
            "current_x_lateral": current_x_lateral,
            "draft": draft,
            "loa": loa,
            "los": los,
            "lpp": lpp,
            "rho_air": rho_air,
            "rho_water": rho_water,
            "skegs": skegs,
            "wind_frontal_area": wind_frontal_area,
            "wind_lateral_area": wind_lateral_area,
            "wind_x_lateral": wind_x_lateral,
            "x_los": x_los,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        beam = d.pop("beam")

        bow_angle_rad = d.pop("bow_angle_rad")

        c_wl_aft = d.pop("c_wl_aft")

        current_frontal_area = d.pop("current_frontal_area")

        current_lateral_area = d.pop("current_lateral_area")

        current_x_lateral = d.pop("current_x_lateral")

        draft = d.pop("draft")

        loa = d.pop("loa")

        los = d.pop("los")

        lpp = d.pop("lpp")

        rho_air = d.pop("rho_air")

        rho_water = d.pop("rho_water")

        skegs = []
        _skegs = d.pop("skegs")
        for skegs_item_data in (_skegs):
            skegs_item = cast(list[float], skegs_item_data)

            skegs.append(skegs_item)


        wind_frontal_area = d.pop("wind_frontal_area")

        wind_lateral_area = d.pop("wind_lateral_area")

        wind_x_lateral = d.pop("wind_x_lateral")

        x_los = d.pop("x_los")

        hull_summary = cls(
            beam=beam,
            bow_angle_rad=bow_angle_rad,
            c_wl_aft=c_wl_aft,
            current_frontal_area=current_frontal_area,
            current_lateral_area=current_lateral_area,
            current_x_lateral=current_x_lateral,
            draft=draft,
            loa=loa,
            los=los,
            lpp=lpp,
            rho_air=rho_air,
            rho_water=rho_water,
            skegs=skegs,
            wind_frontal_area=wind_frontal_area,
            wind_lateral_area=wind_lateral_area,
            wind_x_lateral=wind_x_lateral,
            x_los=x_los,
        )


        hull_summary.additional_properties = d
        return hull_summary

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
