from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.scenario_case_summary import ScenarioCaseSummary





T = TypeVar("T", bound="ScenarioCase")



@_attrs_define
class ScenarioCase:
    """ A scenario job's one case.

        Attributes:
            attempts (int): Times it was leased.
            case (int): The case's number in its job.
            deliveries (int): Results received for it, duplicates included (one is stored).
            reused (bool): Its result was copied from an earlier case with the same inputs.
            summary (ScenarioCaseSummary): The run's summary.
            finished_at (None | str | Unset):
            worker (None | str | Unset): The worker that computed it.
     """

    attempts: int
    case: int
    deliveries: int
    reused: bool
    summary: ScenarioCaseSummary
    finished_at: None | str | Unset = UNSET
    worker: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.scenario_case_summary import ScenarioCaseSummary # noqa: PLC0415
        attempts = self.attempts

        case = self.case

        deliveries = self.deliveries

        reused = self.reused

        summary = self.summary.to_dict()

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
            "attempts": attempts,
            "case": case,
            "deliveries": deliveries,
            "reused": reused,
            "summary": summary,
        })
        if finished_at is not UNSET:
            field_dict["finished_at"] = finished_at
        if worker is not UNSET:
            field_dict["worker"] = worker

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.scenario_case_summary import ScenarioCaseSummary # noqa: PLC0415
        d = dict(src_dict)
        attempts = d.pop("attempts")

        case = d.pop("case")

        deliveries = d.pop("deliveries")

        reused = d.pop("reused")

        summary = ScenarioCaseSummary.from_dict(d.pop("summary"))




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


        scenario_case = cls(
            attempts=attempts,
            case=case,
            deliveries=deliveries,
            reused=reused,
            summary=summary,
            finished_at=finished_at,
            worker=worker,
        )


        scenario_case.additional_properties = d
        return scenario_case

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
