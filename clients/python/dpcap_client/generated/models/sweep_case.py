from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="SweepCase")



@_attrs_define
class SweepCase:
    """ A sweep's case: its result beside how it was computed.

        Attributes:
            direction_deg (float):
            max_heading_error_deg (float):
            max_position_error_m (float):
            passed (bool):
            seed (int):
            simulated_s (float):
            speed_kn (float):
            attempts (int): Times it was leased.
            case (int): The case's number in its job.
            deliveries (int): Results received for it, duplicates included (one is stored).
            reused (bool): Its result was copied from an earlier case with the same inputs.
            has_timeseries (bool): Whether `/cases/{case}/timeseries` has its series (grid cases; not adaptive ones).
            failure_time_s (float | None | Unset):
            finished_at (None | str | Unset):
            worker (None | str | Unset): The worker that computed it.
     """

    direction_deg: float
    max_heading_error_deg: float
    max_position_error_m: float
    passed: bool
    seed: int
    simulated_s: float
    speed_kn: float
    attempts: int
    case: int
    deliveries: int
    reused: bool
    has_timeseries: bool
    failure_time_s: float | None | Unset = UNSET
    finished_at: None | str | Unset = UNSET
    worker: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        direction_deg = self.direction_deg

        max_heading_error_deg = self.max_heading_error_deg

        max_position_error_m = self.max_position_error_m

        passed = self.passed

        seed = self.seed

        simulated_s = self.simulated_s

        speed_kn = self.speed_kn

        attempts = self.attempts

        case = self.case

        deliveries = self.deliveries

        reused = self.reused

        has_timeseries = self.has_timeseries

        failure_time_s: float | None | Unset
        if isinstance(self.failure_time_s, Unset):
            failure_time_s = UNSET
        else:
            failure_time_s = self.failure_time_s

        finished_at: None | str | Unset
        if isinstance(self.finished_at, Unset):
            finished_at = UNSET
        else:
            finished_at = self.finished_at

        worker: None | str | Unset
        if isinstance(self.worker, Unset):
            worker = UNSET
        else:
            worker = self.worker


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
            "attempts": attempts,
            "case": case,
            "deliveries": deliveries,
            "reused": reused,
            "has_timeseries": has_timeseries,
        })
        if failure_time_s is not UNSET:
            field_dict["failure_time_s"] = failure_time_s
        if finished_at is not UNSET:
            field_dict["finished_at"] = finished_at
        if worker is not UNSET:
            field_dict["worker"] = worker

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

        attempts = d.pop("attempts")

        case = d.pop("case")

        deliveries = d.pop("deliveries")

        reused = d.pop("reused")

        has_timeseries = d.pop("has_timeseries")

        def _parse_failure_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        failure_time_s = _parse_failure_time_s(d.pop("failure_time_s", UNSET))


        def _parse_finished_at(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        finished_at = _parse_finished_at(d.pop("finished_at", UNSET))


        def _parse_worker(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        worker = _parse_worker(d.pop("worker", UNSET))


        sweep_case = cls(
            direction_deg=direction_deg,
            max_heading_error_deg=max_heading_error_deg,
            max_position_error_m=max_position_error_m,
            passed=passed,
            seed=seed,
            simulated_s=simulated_s,
            speed_kn=speed_kn,
            attempts=attempts,
            case=case,
            deliveries=deliveries,
            reused=reused,
            has_timeseries=has_timeseries,
            failure_time_s=failure_time_s,
            finished_at=finished_at,
            worker=worker,
        )


        sweep_case.additional_properties = d
        return sweep_case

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
