from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="SweepRequestCriteriaType0")



@_attrs_define
class SweepRequestCriteriaType0:
    """ 
        Attributes:
            max_heading_error_deg (float | Unset): largest |heading error|, deg, in (0, 180] (15)
            max_position_error_loa (float | Unset): largest midship distance from the setpoint, in Loa (0.7)
            stop_on_failure (bool | Unset): stop a run at its first failure (true)
     """

    max_heading_error_deg: float | Unset = UNSET
    max_position_error_loa: float | Unset = UNSET
    stop_on_failure: bool | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        max_heading_error_deg = self.max_heading_error_deg

        max_position_error_loa = self.max_position_error_loa

        stop_on_failure = self.stop_on_failure


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if max_heading_error_deg is not UNSET:
            field_dict["max_heading_error_deg"] = max_heading_error_deg
        if max_position_error_loa is not UNSET:
            field_dict["max_position_error_loa"] = max_position_error_loa
        if stop_on_failure is not UNSET:
            field_dict["stop_on_failure"] = stop_on_failure

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_heading_error_deg = d.pop("max_heading_error_deg", UNSET)

        max_position_error_loa = d.pop("max_position_error_loa", UNSET)

        stop_on_failure = d.pop("stop_on_failure", UNSET)

        sweep_request_criteria_type_0 = cls(
            max_heading_error_deg=max_heading_error_deg,
            max_position_error_loa=max_position_error_loa,
            stop_on_failure=stop_on_failure,
        )

        return sweep_request_criteria_type_0

