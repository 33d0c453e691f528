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
  from ..models.level_3_case import Level3Case





T = TypeVar("T", bound="Level3CaseResult")



@_attrs_define
class Level3CaseResult:
    """ One run's outcome.

        Attributes:
            case (Level3Case): One Level 3 run: a mean wind speed (m/s) from a direction (deg), a seed, and the redundancy
                group lost (none: intact).
            max_heading_error_deg (float):
            max_position_error_m (float):
            passed (bool):
            simulated_s (float):
            failure (FailureOutcome | None | Unset):
            statistics (DeviationStatistics | None | Unset):
     """

    case: Level3Case
    max_heading_error_deg: float
    max_position_error_m: float
    passed: bool
    simulated_s: float
    failure: FailureOutcome | None | Unset = UNSET
    statistics: DeviationStatistics | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.deviation_statistics import DeviationStatistics # noqa: PLC0415
        from ..models.failure_outcome import FailureOutcome # noqa: PLC0415
        from ..models.level_3_case import Level3Case # noqa: PLC0415
        case = self.case.to_dict()

        max_heading_error_deg = self.max_heading_error_deg

        max_position_error_m = self.max_position_error_m

        passed = self.passed

        simulated_s = self.simulated_s

        failure: dict[str, Any] | None | Unset
        if isinstance(self.failure, Unset):
            failure = UNSET
        elif isinstance(self.failure, FailureOutcome):
            failure = self.failure.to_dict()
        else:
            failure = self.failure

        statistics: dict[str, Any] | None | Unset
        if isinstance(self.statistics, Unset):
            statistics = UNSET
        elif isinstance(self.statistics, DeviationStatistics):
            statistics = self.statistics.to_dict()
        else:
            statistics = self.statistics


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "case": case,
            "max_heading_error_deg": max_heading_error_deg,
            "max_position_error_m": max_position_error_m,
            "passed": passed,
            "simulated_s": simulated_s,
        })
        if failure is not UNSET:
            field_dict["failure"] = failure
        if statistics is not UNSET:
            field_dict["statistics"] = statistics

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.deviation_statistics import DeviationStatistics # noqa: PLC0415
        from ..models.failure_outcome import FailureOutcome # noqa: PLC0415
        from ..models.level_3_case import Level3Case # noqa: PLC0415
        d = dict(src_dict)
        case = Level3Case.from_dict(d.pop("case"))




        max_heading_error_deg = d.pop("max_heading_error_deg")

        max_position_error_m = d.pop("max_position_error_m")

        passed = d.pop("passed")

        simulated_s = d.pop("simulated_s")

        def _parse_failure(data: object) -> FailureOutcome | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                failure_type_0 = FailureOutcome.from_dict(data)



                return failure_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FailureOutcome | None | Unset, data)

        failure = _parse_failure(d.pop("failure", UNSET))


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


        level_3_case_result = cls(
            case=case,
            max_heading_error_deg=max_heading_error_deg,
            max_position_error_m=max_position_error_m,
            passed=passed,
            simulated_s=simulated_s,
            failure=failure,
            statistics=statistics,
        )


        level_3_case_result.additional_properties = d
        return level_3_case_result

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
