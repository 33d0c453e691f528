from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.level_3_report import Level3Report
  from ..models.level_3_search import Level3Search
  from ..models.polar_level_1 import PolarLevel1





T = TypeVar("T", bound="JobLevel3")



@_attrs_define
class JobLevel3:
    """ A Level 3 job's progress and, once complete, its report.

        Attributes:
            complete (bool): Every direction of every condition is searched.
            done (int): Searches (direction x condition) finished, of `total`.
            job (int):
            revision (int):
            searches (list[Level3Search]): Each finished search, in case order.
            total (int):
            vessel (str):
            level1 (None | PolarLevel1 | Unset):
            report (Level3Report | None | Unset):
     """

    complete: bool
    done: int
    job: int
    revision: int
    searches: list[Level3Search]
    total: int
    vessel: str
    level1: None | PolarLevel1 | Unset = UNSET
    report: Level3Report | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.level_3_report import Level3Report # noqa: PLC0415
        from ..models.level_3_search import Level3Search # noqa: PLC0415
        from ..models.polar_level_1 import PolarLevel1 # noqa: PLC0415
        complete = self.complete

        done = self.done

        job = self.job

        revision = self.revision

        searches = []
        for searches_item_data in self.searches:
            searches_item = searches_item_data.to_dict()
            searches.append(searches_item)



        total = self.total

        vessel = self.vessel

        level1: dict[str, Any] | None | Unset
        if isinstance(self.level1, Unset):
            level1 = UNSET
        elif isinstance(self.level1, PolarLevel1):
            level1 = self.level1.to_dict()
        else:
            level1 = self.level1

        report: dict[str, Any] | None | Unset
        if isinstance(self.report, Unset):
            report = UNSET
        elif isinstance(self.report, Level3Report):
            report = self.report.to_dict()
        else:
            report = self.report


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "complete": complete,
            "done": done,
            "job": job,
            "revision": revision,
            "searches": searches,
            "total": total,
            "vessel": vessel,
        })
        if level1 is not UNSET:
            field_dict["level1"] = level1
        if report is not UNSET:
            field_dict["report"] = report

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.level_3_report import Level3Report # noqa: PLC0415
        from ..models.level_3_search import Level3Search # noqa: PLC0415
        from ..models.polar_level_1 import PolarLevel1 # noqa: PLC0415
        d = dict(src_dict)
        complete = d.pop("complete")

        done = d.pop("done")

        job = d.pop("job")

        revision = d.pop("revision")

        searches = []
        _searches = d.pop("searches")
        for searches_item_data in (_searches):
            searches_item = Level3Search.from_dict(searches_item_data)



            searches.append(searches_item)


        total = d.pop("total")

        vessel = d.pop("vessel")

        def _parse_level1(data: object) -> None | PolarLevel1 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                level1_type_0 = PolarLevel1.from_dict(data)



                return level1_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PolarLevel1 | Unset, data)

        level1 = _parse_level1(d.pop("level1", UNSET))


        def _parse_report(data: object) -> Level3Report | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                report_type_0 = Level3Report.from_dict(data)



                return report_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Level3Report | None | Unset, data)

        report = _parse_report(d.pop("report", UNSET))


        job_level_3 = cls(
            complete=complete,
            done=done,
            job=job,
            revision=revision,
            searches=searches,
            total=total,
            vessel=vessel,
            level1=level1,
            report=report,
        )


        job_level_3.additional_properties = d
        return job_level_3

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
