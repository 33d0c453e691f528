from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.level_3_condition import Level3Condition
  from ..models.level_3_failure import Level3Failure
  from ..models.level_3_options import Level3Options
  from ..models.level_3_report_statistics import Level3ReportStatistics
  from ..models.numbers import Numbers
  from ..models.worst_case import WorstCase





T = TypeVar("T", bound="Level3Report")



@_attrs_define
class Level3Report:
    """ The `dpcap level3` JSON: as `dpcap level1`'s, plus statistics per case and direction.

        Attributes:
            directions_deg (list[float]):
            froude_scale (float):
            intact (Level3Condition): One condition over all directions.
            notation (str): e.g. "DP capability-L3(10, 8, 6, 4)"
            numbers (Numbers): A, B, C, D of the notation (C, D null when NA).
            options (Level3Options): How a Level 3 study runs.
            runs (int): Runs simulated, and their simulated time, s.
            simulated_s (float):
            statistics (Level3ReportStatistics): Per case ("intact" and each group) and direction: the deviation statistics
                of the worst
                realisation at the limiting wind (null where nothing holds).
            vessel (str):
            failures (list[Level3Failure] | None | Unset):
            worst_case (None | Unset | WorstCase):
     """

    directions_deg: list[float]
    froude_scale: float
    intact: Level3Condition
    notation: str
    numbers: Numbers
    options: Level3Options
    runs: int
    simulated_s: float
    statistics: Level3ReportStatistics
    vessel: str
    failures: list[Level3Failure] | None | Unset = UNSET
    worst_case: None | Unset | WorstCase = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.level_3_condition import Level3Condition # noqa: PLC0415
        from ..models.level_3_failure import Level3Failure # noqa: PLC0415
        from ..models.level_3_options import Level3Options # noqa: PLC0415
        from ..models.level_3_report_statistics import Level3ReportStatistics # noqa: PLC0415
        from ..models.numbers import Numbers # noqa: PLC0415
        from ..models.worst_case import WorstCase # noqa: PLC0415
        directions_deg = self.directions_deg



        froude_scale = self.froude_scale

        intact = self.intact.to_dict()

        notation = self.notation

        numbers = self.numbers.to_dict()

        options = self.options.to_dict()

        runs = self.runs

        simulated_s = self.simulated_s

        statistics = self.statistics.to_dict()

        vessel = self.vessel

        failures: list[dict[str, Any]] | None | Unset
        if isinstance(self.failures, Unset):
            failures = UNSET
        elif isinstance(self.failures, list):
            failures = []
            for failures_type_0_item_data in self.failures:
                failures_type_0_item = failures_type_0_item_data.to_dict()
                failures.append(failures_type_0_item)


        else:
            failures = self.failures

        worst_case: dict[str, Any] | None | Unset
        if isinstance(self.worst_case, Unset):
            worst_case = UNSET
        elif isinstance(self.worst_case, WorstCase):
            worst_case = self.worst_case.to_dict()
        else:
            worst_case = self.worst_case


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "directions_deg": directions_deg,
            "froude_scale": froude_scale,
            "intact": intact,
            "notation": notation,
            "numbers": numbers,
            "options": options,
            "runs": runs,
            "simulated_s": simulated_s,
            "statistics": statistics,
            "vessel": vessel,
        })
        if failures is not UNSET:
            field_dict["failures"] = failures
        if worst_case is not UNSET:
            field_dict["worst_case"] = worst_case

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.level_3_condition import Level3Condition # noqa: PLC0415
        from ..models.level_3_failure import Level3Failure # noqa: PLC0415
        from ..models.level_3_options import Level3Options # noqa: PLC0415
        from ..models.level_3_report_statistics import Level3ReportStatistics # noqa: PLC0415
        from ..models.numbers import Numbers # noqa: PLC0415
        from ..models.worst_case import WorstCase # noqa: PLC0415
        d = dict(src_dict)
        directions_deg = cast(list[float], d.pop("directions_deg"))


        froude_scale = d.pop("froude_scale")

        intact = Level3Condition.from_dict(d.pop("intact"))




        notation = d.pop("notation")

        numbers = Numbers.from_dict(d.pop("numbers"))




        options = Level3Options.from_dict(d.pop("options"))




        runs = d.pop("runs")

        simulated_s = d.pop("simulated_s")

        statistics = Level3ReportStatistics.from_dict(d.pop("statistics"))




        vessel = d.pop("vessel")

        def _parse_failures(data: object) -> list[Level3Failure] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                failures_type_0 = []
                _failures_type_0 = data
                for failures_type_0_item_data in (_failures_type_0):
                    failures_type_0_item = Level3Failure.from_dict(failures_type_0_item_data)



                    failures_type_0.append(failures_type_0_item)

                return failures_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[Level3Failure] | None | Unset, data)

        failures = _parse_failures(d.pop("failures", UNSET))


        def _parse_worst_case(data: object) -> None | Unset | WorstCase:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                worst_case_type_0 = WorstCase.from_dict(data)



                return worst_case_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | WorstCase, data)

        worst_case = _parse_worst_case(d.pop("worst_case", UNSET))


        level_3_report = cls(
            directions_deg=directions_deg,
            froude_scale=froude_scale,
            intact=intact,
            notation=notation,
            numbers=numbers,
            options=options,
            runs=runs,
            simulated_s=simulated_s,
            statistics=statistics,
            vessel=vessel,
            failures=failures,
            worst_case=worst_case,
        )


        level_3_report.additional_properties = d
        return level_3_report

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
