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





T = TypeVar("T", bound="DirectionLimit")



@_attrs_define
class DirectionLimit:
    """ One direction's Level 3 limit in one condition.

        Attributes:
            cases (list[Level3CaseResult]): Every run of the search.
            direction_deg (float):
            dp_number (int):
            limit_wind_mps (float): Highest wind seen to hold (every seed), m/s.
            statistics (DeviationStatistics | None | Unset):
            transient (FailureOutcome | None | Unset):
     """

    cases: list[Level3CaseResult]
    direction_deg: float
    dp_number: int
    limit_wind_mps: float
    statistics: DeviationStatistics | None | Unset = UNSET
    transient: FailureOutcome | None | Unset = UNSET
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
            "cases": cases,
            "direction_deg": direction_deg,
            "dp_number": dp_number,
            "limit_wind_mps": limit_wind_mps,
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


        direction_limit = cls(
            cases=cases,
            direction_deg=direction_deg,
            dp_number=dp_number,
            limit_wind_mps=limit_wind_mps,
            statistics=statistics,
            transient=transient,
        )


        direction_limit.additional_properties = d
        return direction_limit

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
