from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="FailureOutcome")



@_attrs_define
class FailureOutcome:
    """ What a lost redundancy group did to the run.

        Attributes:
            at_s (float): When the group was lost, s.
            group (str):
            max_heading_error_deg (float): Largest |heading deviation| after the failure, deg.
            max_position_error_m (float): Largest position deviation after the failure, m.
            thrusters_lost (list[str]): The thrusters it took down.
            recovery_time_s (float | None | Unset): Time from the failure until the vessel was last outside the criteria: 0
                when it never
                left them, null when it was still outside them at the end (or the run has no criteria).
     """

    at_s: float
    group: str
    max_heading_error_deg: float
    max_position_error_m: float
    thrusters_lost: list[str]
    recovery_time_s: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        at_s = self.at_s

        group = self.group

        max_heading_error_deg = self.max_heading_error_deg

        max_position_error_m = self.max_position_error_m

        thrusters_lost = self.thrusters_lost



        recovery_time_s: float | None | Unset
        if isinstance(self.recovery_time_s, Unset):
            recovery_time_s = UNSET
        else:
            recovery_time_s = self.recovery_time_s


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "at_s": at_s,
            "group": group,
            "max_heading_error_deg": max_heading_error_deg,
            "max_position_error_m": max_position_error_m,
            "thrusters_lost": thrusters_lost,
        })
        if recovery_time_s is not UNSET:
            field_dict["recovery_time_s"] = recovery_time_s

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        at_s = d.pop("at_s")

        group = d.pop("group")

        max_heading_error_deg = d.pop("max_heading_error_deg")

        max_position_error_m = d.pop("max_position_error_m")

        thrusters_lost = cast(list[str], d.pop("thrusters_lost"))


        def _parse_recovery_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        recovery_time_s = _parse_recovery_time_s(d.pop("recovery_time_s", UNSET))


        failure_outcome = cls(
            at_s=at_s,
            group=group,
            max_heading_error_deg=max_heading_error_deg,
            max_position_error_m=max_position_error_m,
            thrusters_lost=thrusters_lost,
            recovery_time_s=recovery_time_s,
        )


        failure_outcome.additional_properties = d
        return failure_outcome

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
