from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.edition import Edition
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.best_heading import BestHeading
  from ..models.case_operability import CaseOperability
  from ..models.failure_operability import FailureOperability
  from ..models.file_conventions import FileConventions





T = TypeVar("T", bound="OperabilityReport")



@_attrs_define
class OperabilityReport:
    """ An operability answer: the vessel, the criterion, the data's source and the result.

        Attributes:
            best_heading (BestHeading): The best-heading policy per condition.
            failures (list[FailureOperability]):
            first_time (str):
            headings_deg (list[float]):
            hours (int): Steps used (not skipped).
            intact (CaseOperability): One condition at fixed headings: per heading of `headings_deg`.
            last_time (str):
            skipped_hours (int):
            step_h (float):
            utilisation_limit (float):
            conventions (str):
            criterion (str): How a state is judged.
            dynamic_factor (float):
            edition (Edition): Which text of DNV-ST-0111 a computation follows where the editions differ (cycloidal eta1,
                permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
            vessel (str):
            best_in_sector (BestHeading | None | Unset):
            sector_deg (list[float] | None | Unset):
            worst_case (CaseOperability | None | Unset):
            credit (None | str | Unset):
            file_conventions (FileConventions | None | Unset):
            source (None | str | Unset): Where the weather comes from (a file name), and whom its data credits.
     """

    best_heading: BestHeading
    failures: list[FailureOperability]
    first_time: str
    headings_deg: list[float]
    hours: int
    intact: CaseOperability
    last_time: str
    skipped_hours: int
    step_h: float
    utilisation_limit: float
    conventions: str
    criterion: str
    dynamic_factor: float
    edition: Edition
    vessel: str
    best_in_sector: BestHeading | None | Unset = UNSET
    sector_deg: list[float] | None | Unset = UNSET
    worst_case: CaseOperability | None | Unset = UNSET
    credit: None | str | Unset = UNSET
    file_conventions: FileConventions | None | Unset = UNSET
    source: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.best_heading import BestHeading # noqa: PLC0415
        from ..models.case_operability import CaseOperability # noqa: PLC0415
        from ..models.failure_operability import FailureOperability # noqa: PLC0415
        from ..models.file_conventions import FileConventions # noqa: PLC0415
        best_heading = self.best_heading.to_dict()

        failures = []
        for failures_item_data in self.failures:
            failures_item = failures_item_data.to_dict()
            failures.append(failures_item)



        first_time = self.first_time

        headings_deg = self.headings_deg



        hours = self.hours

        intact = self.intact.to_dict()

        last_time = self.last_time

        skipped_hours = self.skipped_hours

        step_h = self.step_h

        utilisation_limit = self.utilisation_limit

        conventions = self.conventions

        criterion = self.criterion

        dynamic_factor = self.dynamic_factor

        edition = self.edition.value

        vessel = self.vessel

        best_in_sector: dict[str, Any] | None | Unset
        if isinstance(self.best_in_sector, Unset):
            best_in_sector = UNSET
        elif isinstance(self.best_in_sector, BestHeading):
            best_in_sector = self.best_in_sector.to_dict()
        else:
            best_in_sector = self.best_in_sector

        sector_deg: list[float] | None | Unset
        if isinstance(self.sector_deg, Unset):
            sector_deg = UNSET
        elif isinstance(self.sector_deg, list):
            sector_deg = self.sector_deg


        else:
            sector_deg = self.sector_deg

        worst_case: dict[str, Any] | None | Unset
        if isinstance(self.worst_case, Unset):
            worst_case = UNSET
        elif isinstance(self.worst_case, CaseOperability):
            worst_case = self.worst_case.to_dict()
        else:
            worst_case = self.worst_case

        credit: None | str | Unset
        if isinstance(self.credit, Unset):
            credit = UNSET
        else:
            credit = self.credit

        file_conventions: dict[str, Any] | None | Unset
        if isinstance(self.file_conventions, Unset):
            file_conventions = UNSET
        elif isinstance(self.file_conventions, FileConventions):
            file_conventions = self.file_conventions.to_dict()
        else:
            file_conventions = self.file_conventions

        source: None | str | Unset
        if isinstance(self.source, Unset):
            source = UNSET
        else:
            source = self.source


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "best_heading": best_heading,
            "failures": failures,
            "first_time": first_time,
            "headings_deg": headings_deg,
            "hours": hours,
            "intact": intact,
            "last_time": last_time,
            "skipped_hours": skipped_hours,
            "step_h": step_h,
            "utilisation_limit": utilisation_limit,
            "conventions": conventions,
            "criterion": criterion,
            "dynamic_factor": dynamic_factor,
            "edition": edition,
            "vessel": vessel,
        })
        if best_in_sector is not UNSET:
            field_dict["best_in_sector"] = best_in_sector
        if sector_deg is not UNSET:
            field_dict["sector_deg"] = sector_deg
        if worst_case is not UNSET:
            field_dict["worst_case"] = worst_case
        if credit is not UNSET:
            field_dict["credit"] = credit
        if file_conventions is not UNSET:
            field_dict["file_conventions"] = file_conventions
        if source is not UNSET:
            field_dict["source"] = source

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.best_heading import BestHeading # noqa: PLC0415
        from ..models.case_operability import CaseOperability # noqa: PLC0415
        from ..models.failure_operability import FailureOperability # noqa: PLC0415
        from ..models.file_conventions import FileConventions # noqa: PLC0415
        d = dict(src_dict)
        best_heading = BestHeading.from_dict(d.pop("best_heading"))




        failures = []
        _failures = d.pop("failures")
        for failures_item_data in (_failures):
            failures_item = FailureOperability.from_dict(failures_item_data)



            failures.append(failures_item)


        first_time = d.pop("first_time")

        headings_deg = cast(list[float], d.pop("headings_deg"))


        hours = d.pop("hours")

        intact = CaseOperability.from_dict(d.pop("intact"))




        last_time = d.pop("last_time")

        skipped_hours = d.pop("skipped_hours")

        step_h = d.pop("step_h")

        utilisation_limit = d.pop("utilisation_limit")

        conventions = d.pop("conventions")

        criterion = d.pop("criterion")

        dynamic_factor = d.pop("dynamic_factor")

        edition = Edition(d.pop("edition"))




        vessel = d.pop("vessel")

        def _parse_best_in_sector(data: object) -> BestHeading | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                best_in_sector_type_0 = BestHeading.from_dict(data)



                return best_in_sector_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BestHeading | None | Unset, data)

        best_in_sector = _parse_best_in_sector(d.pop("best_in_sector", UNSET))


        def _parse_sector_deg(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                sector_deg_type_0 = cast(list[float], data)

                return sector_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        sector_deg = _parse_sector_deg(d.pop("sector_deg", UNSET))


        def _parse_worst_case(data: object) -> CaseOperability | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                worst_case_type_0 = CaseOperability.from_dict(data)



                return worst_case_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CaseOperability | None | Unset, data)

        worst_case = _parse_worst_case(d.pop("worst_case", UNSET))


        def _parse_credit(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        credit = _parse_credit(d.pop("credit", UNSET))


        def _parse_file_conventions(data: object) -> FileConventions | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                file_conventions_type_0 = FileConventions.from_dict(data)



                return file_conventions_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FileConventions | None | Unset, data)

        file_conventions = _parse_file_conventions(d.pop("file_conventions", UNSET))


        def _parse_source(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        source = _parse_source(d.pop("source", UNSET))


        operability_report = cls(
            best_heading=best_heading,
            failures=failures,
            first_time=first_time,
            headings_deg=headings_deg,
            hours=hours,
            intact=intact,
            last_time=last_time,
            skipped_hours=skipped_hours,
            step_h=step_h,
            utilisation_limit=utilisation_limit,
            conventions=conventions,
            criterion=criterion,
            dynamic_factor=dynamic_factor,
            edition=edition,
            vessel=vessel,
            best_in_sector=best_in_sector,
            sector_deg=sector_deg,
            worst_case=worst_case,
            credit=credit,
            file_conventions=file_conventions,
            source=source,
        )


        operability_report.additional_properties = d
        return operability_report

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
