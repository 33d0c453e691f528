from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="AdaptiveSummary")



@_attrs_define
class AdaptiveSummary:
    """ An adaptive search's outcome without its cases: what a polar reports per direction.

        Attributes:
            cases (int): Cases the search ran.
            direction_deg (float):
            failing_kn (float): Lowest speed found to fail, kn.
            limit_kn (float): Highest speed found to pass with every seed, kn.
            position_error_spread_m (float): Spread over the seeds of the largest position error at `limit_kn`, m.
     """

    cases: int
    direction_deg: float
    failing_kn: float
    limit_kn: float
    position_error_spread_m: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        cases = self.cases

        direction_deg = self.direction_deg

        failing_kn = self.failing_kn

        limit_kn = self.limit_kn

        position_error_spread_m = self.position_error_spread_m


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "cases": cases,
            "direction_deg": direction_deg,
            "failing_kn": failing_kn,
            "limit_kn": limit_kn,
            "position_error_spread_m": position_error_spread_m,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cases = d.pop("cases")

        direction_deg = d.pop("direction_deg")

        failing_kn = d.pop("failing_kn")

        limit_kn = d.pop("limit_kn")

        position_error_spread_m = d.pop("position_error_spread_m")

        adaptive_summary = cls(
            cases=cases,
            direction_deg=direction_deg,
            failing_kn=failing_kn,
            limit_kn=limit_kn,
            position_error_spread_m=position_error_spread_m,
        )


        adaptive_summary.additional_properties = d
        return adaptive_summary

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
