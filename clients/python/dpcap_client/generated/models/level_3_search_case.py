from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.deviation_statistics import DeviationStatistics
  from ..models.failure_outcome import FailureOutcome
  from ..models.level_3_case_result import Level3CaseResult





T = TypeVar("T", bound="Level3SearchCase")



@_attrs_define
class Level3SearchCase:
    """ A Level 3 job's case: one direction's search in one condition, every run it made.

        Attributes:
            cases (list[Level3CaseResult]): Every run of the search.
            direction_deg (float):
            dp_number (int):
            limit_wind_mps (float): Highest wind seen to hold (every seed), m/s.
            attempts (int): Times it was leased.
            case (int): The case's number in its job.
            deliveries (int): Results received for it, duplicates included (one is stored).
            reused (bool): Its result was copied from an earlier case with the same inputs.
            condition (str): "intact" or the redundancy group lost.
            has_timeseries (bool): Whether `/cases/{case}/timeseries` has the footprint of the worst realisation at the
                limit (not where nothing holds).
            statistics (DeviationStatistics | None | Unset):
            transient (FailureOutcome | None | Unset):
            finished_at (None | str | Unset):
            worker (None | str | Unset): The worker that computed it.
     """

    cases: list[Level3CaseResult]
    direction_deg: float
    dp_number: int
    limit_wind_mps: float
    attempts: int
    case: int
    deliveries: int
    reused: bool
    condition: str
    has_timeseries: bool
    statistics: DeviationStatistics | None | Unset = UNSET
    transient: FailureOutcome | None | Unset = UNSET
    finished_at: None | str | Unset = UNSET
    worker: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.deviation_statistics import DeviationStatistics # noqa: PLC0415
        from ..models.failure_outcome import FailureOutcome # noqa: PLC0415
        from ..models.level_3_case_result import Level3CaseResult # noqa: PLC0415
        cases = []
        for cases_item_data in self.cases:
            cases_item = cases_item_data.to_dict()
            cases.append(cases_item)



        direction_deg = self.direction_deg

        dp_number = self.dp_number

        limit_wind_mps = self.limit_wind_mps

        attempts = self.attempts

        case = self.case

        deliveries = self.deliveries

        reused = self.reused

        condition = self.condition

        has_timeseries = self.has_timeseries

        statistics: dict[str, Any] | None | Unset
        if isinstance(self.statistics, Unset):
            statistics = UNSET
        elif isinstance(self.statistics, DeviationStatistics):
            statistics = self.statistics.to_dict()
        else:
            statistics = self.statistics

        transient: dict[str, Any] | None | Unset
        if isinstance(self.transient, Unset):
            transient = UNSET
        elif isinstance(self.transient, FailureOutcome):
            transient = self.transient.to_dict()
        else:
            transient = self.transient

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
            "cases": cases,
            "direction_deg": direction_deg,
            "dp_number": dp_number,
            "limit_wind_mps": limit_wind_mps,
            "attempts": attempts,
            "case": case,
            "deliveries": deliveries,
            "reused": reused,
            "condition": condition,
            "has_timeseries": has_timeseries,
        })
        if statistics is not UNSET:
            field_dict["statistics"] = statistics
        if transient is not UNSET:
            field_dict["transient"] = transient
        if finished_at is not UNSET:
            field_dict["finished_at"] = finished_at
        if worker is not UNSET:
            field_dict["worker"] = worker

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.deviation_statistics import DeviationStatistics # noqa: PLC0415
        from ..models.failure_outcome import FailureOutcome # noqa: PLC0415
        from ..models.level_3_case_result import Level3CaseResult # noqa: PLC0415
        d = dict(src_dict)
        cases = []
        _cases = d.pop("cases")
        for cases_item_data in (_cases):
            cases_item = Level3CaseResult.from_dict(cases_item_data)



            cases.append(cases_item)


        direction_deg = d.pop("direction_deg")

        dp_number = d.pop("dp_number")

        limit_wind_mps = d.pop("limit_wind_mps")

        attempts = d.pop("attempts")

        case = d.pop("case")

        deliveries = d.pop("deliveries")

        reused = d.pop("reused")

        condition = d.pop("condition")

        has_timeseries = d.pop("has_timeseries")

        def _parse_statistics(data: object) -> DeviationStatistics | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                statistics_type_0 = DeviationStatistics.from_dict(data)



                return statistics_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DeviationStatistics | None | Unset, data)

        statistics = _parse_statistics(d.pop("statistics", UNSET))


        def _parse_transient(data: object) -> FailureOutcome | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                transient_type_0 = FailureOutcome.from_dict(data)



                return transient_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FailureOutcome | None | Unset, data)

        transient = _parse_transient(d.pop("transient", UNSET))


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


        level_3_search_case = cls(
            cases=cases,
            direction_deg=direction_deg,
            dp_number=dp_number,
            limit_wind_mps=limit_wind_mps,
            attempts=attempts,
            case=case,
            deliveries=deliveries,
            reused=reused,
            condition=condition,
            has_timeseries=has_timeseries,
            statistics=statistics,
            transient=transient,
            finished_at=finished_at,
            worker=worker,
        )


        level_3_search_case.additional_properties = d
        return level_3_search_case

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
