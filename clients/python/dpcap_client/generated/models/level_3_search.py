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





T = TypeVar("T", bound="Level3Search")



@_attrs_define
class Level3Search:
    """ One direction's search in one condition: its limit and the worst realisation there.

        Attributes:
            case (int): The case number: its footprint (the worst realisation at the limit) is
                `/api/v1/jobs/{id}/cases/{case}/timeseries`.
            condition (str): "intact" or the redundancy group lost.
            direction_deg (float):
            dp_number (int):
            has_timeseries (bool):
            limit_wind_mps (float):
            runs (int): Runs the search simulated.
            statistics (DeviationStatistics | None | Unset):
            transient (FailureOutcome | None | Unset):
     """

    case: int
    condition: str
    direction_deg: float
    dp_number: int
    has_timeseries: bool
    limit_wind_mps: float
    runs: int
    statistics: DeviationStatistics | None | Unset = UNSET
    transient: FailureOutcome | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.deviation_statistics import DeviationStatistics # noqa: PLC0415
        from ..models.failure_outcome import FailureOutcome # noqa: PLC0415
        case = self.case

        condition = self.condition

        direction_deg = self.direction_deg

        dp_number = self.dp_number

        has_timeseries = self.has_timeseries

        limit_wind_mps = self.limit_wind_mps

        runs = self.runs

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


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "case": case,
            "condition": condition,
            "direction_deg": direction_deg,
            "dp_number": dp_number,
            "has_timeseries": has_timeseries,
            "limit_wind_mps": limit_wind_mps,
            "runs": runs,
        })
        if statistics is not UNSET:
            field_dict["statistics"] = statistics
        if transient is not UNSET:
            field_dict["transient"] = transient

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.deviation_statistics import DeviationStatistics # noqa: PLC0415
        from ..models.failure_outcome import FailureOutcome # noqa: PLC0415
        d = dict(src_dict)
        case = d.pop("case")

        condition = d.pop("condition")

        direction_deg = d.pop("direction_deg")

        dp_number = d.pop("dp_number")

        has_timeseries = d.pop("has_timeseries")

        limit_wind_mps = d.pop("limit_wind_mps")

        runs = d.pop("runs")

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


        level_3_search = cls(
            case=case,
            condition=condition,
            direction_deg=direction_deg,
            dp_number=dp_number,
            has_timeseries=has_timeseries,
            limit_wind_mps=limit_wind_mps,
            runs=runs,
            statistics=statistics,
            transient=transient,
        )


        level_3_search.additional_properties = d
        return level_3_search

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
