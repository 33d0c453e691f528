from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="CaseResult")



@_attrs_define
class CaseResult:
    """ One case's outcome: the case and its run's station-keeping summary.

        Attributes:
            direction_deg (float):
            max_heading_error_deg (float):
            max_position_error_m (float):
            passed (bool):
            seed (int):
            simulated_s (float):
            speed_kn (float):
            failure_time_s (float | None | Unset):
     """

    direction_deg: float
    max_heading_error_deg: float
    max_position_error_m: float
    passed: bool
    seed: int
    simulated_s: float
    speed_kn: float
    failure_time_s: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        direction_deg = self.direction_deg

        max_heading_error_deg = self.max_heading_error_deg

        max_position_error_m = self.max_position_error_m

        passed = self.passed

        seed = self.seed

        simulated_s = self.simulated_s

        speed_kn = self.speed_kn

        failure_time_s: float | None | Unset
        if isinstance(self.failure_time_s, Unset):
            failure_time_s = UNSET
        else:
            failure_time_s = self.failure_time_s


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "direction_deg": direction_deg,
            "max_heading_error_deg": max_heading_error_deg,
            "max_position_error_m": max_position_error_m,
            "passed": passed,
            "seed": seed,
            "simulated_s": simulated_s,
            "speed_kn": speed_kn,
        })
        if failure_time_s is not UNSET:
            field_dict["failure_time_s"] = failure_time_s

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        direction_deg = d.pop("direction_deg")

        max_heading_error_deg = d.pop("max_heading_error_deg")

        max_position_error_m = d.pop("max_position_error_m")

        passed = d.pop("passed")

        seed = d.pop("seed")

        simulated_s = d.pop("simulated_s")

        speed_kn = d.pop("speed_kn")

        def _parse_failure_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        failure_time_s = _parse_failure_time_s(d.pop("failure_time_s", UNSET))


        case_result = cls(
            direction_deg=direction_deg,
            max_heading_error_deg=max_heading_error_deg,
            max_position_error_m=max_position_error_m,
            passed=passed,
            seed=seed,
            simulated_s=simulated_s,
            speed_kn=speed_kn,
            failure_time_s=failure_time_s,
        )


        case_result.additional_properties = d
        return case_result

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
