from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.file_conventions import FileConventions





T = TypeVar("T", bound="HindcastSummary")



@_attrs_define
class HindcastSummary:
    """ What reading a hindcast found: its steps, the skipped ones, its times and whom it credits.

        Attributes:
            conventions (FileConventions): How a file's wind, wave and current directions are written; every answer names
                them.
            first_time (str):
            last_time (str):
            skipped (int):
            step_h (float):
            steps (int):
            credit (None | str | Unset):
     """

    conventions: FileConventions
    first_time: str
    last_time: str
    skipped: int
    step_h: float
    steps: int
    credit: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.file_conventions import FileConventions # noqa: PLC0415
        conventions = self.conventions.to_dict()

        first_time = self.first_time

        last_time = self.last_time

        skipped = self.skipped

        step_h = self.step_h

        steps = self.steps

        credit: None | str | Unset
        if isinstance(self.credit, Unset):
            credit = UNSET
        else:
            credit = self.credit


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "conventions": conventions,
            "first_time": first_time,
            "last_time": last_time,
            "skipped": skipped,
            "step_h": step_h,
            "steps": steps,
        })
        if credit is not UNSET:
            field_dict["credit"] = credit

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.file_conventions import FileConventions # noqa: PLC0415
        d = dict(src_dict)
        conventions = FileConventions.from_dict(d.pop("conventions"))




        first_time = d.pop("first_time")

        last_time = d.pop("last_time")

        skipped = d.pop("skipped")

        step_h = d.pop("step_h")

        steps = d.pop("steps")

        def _parse_credit(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        credit = _parse_credit(d.pop("credit", UNSET))


        hindcast_summary = cls(
            conventions=conventions,
            first_time=first_time,
            last_time=last_time,
            skipped=skipped,
            step_h=step_h,
            steps=steps,
            credit=credit,
        )


        hindcast_summary.additional_properties = d
        return hindcast_summary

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
