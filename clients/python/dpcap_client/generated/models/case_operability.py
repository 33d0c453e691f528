from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.windows import Windows





T = TypeVar("T", bound="CaseOperability")



@_attrs_define
class CaseOperability:
    """ One condition at fixed headings: per heading of `headings_deg`.

        Attributes:
            by_month (list[list[float | None]]): Per heading, 12 monthly shares (January first), null for a month without
                data.
            workable_share (list[float]): Share of the (not skipped) hours workable, 0 to 1, per heading.
            windows (None | Unset | Windows):
     """

    by_month: list[list[float | None]]
    workable_share: list[float]
    windows: None | Unset | Windows = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.windows import Windows # noqa: PLC0415
        by_month = []
        for by_month_item_data in self.by_month:
            by_month_item = []
            for by_month_item_item_data in by_month_item_data:
                by_month_item_item: float | None
                by_month_item_item = by_month_item_item_data
                by_month_item.append(by_month_item_item)


            by_month.append(by_month_item)



        workable_share = self.workable_share



        windows: dict[str, Any] | None | Unset
        if isinstance(self.windows, Unset):
            windows = UNSET
        elif isinstance(self.windows, Windows):
            windows = self.windows.to_dict()
        else:
            windows = self.windows


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "by_month": by_month,
            "workable_share": workable_share,
        })
        if windows is not UNSET:
            field_dict["windows"] = windows

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.windows import Windows # noqa: PLC0415
        d = dict(src_dict)
        by_month = []
        _by_month = d.pop("by_month")
        for by_month_item_data in (_by_month):
            by_month_item = []
            _by_month_item = by_month_item_data
            for by_month_item_item_data in (_by_month_item):
                def _parse_by_month_item_item(data: object) -> float | None:
                    if data is None:
                        return data
                    return cast(float | None, data)

                by_month_item_item = _parse_by_month_item_item(by_month_item_item_data)

                by_month_item.append(by_month_item_item)

            by_month.append(by_month_item)


        workable_share = cast(list[float], d.pop("workable_share"))


        def _parse_windows(data: object) -> None | Unset | Windows:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                windows_type_0 = Windows.from_dict(data)



                return windows_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | Windows, data)

        windows = _parse_windows(d.pop("windows", UNSET))


        case_operability = cls(
            by_month=by_month,
            workable_share=workable_share,
            windows=windows,
        )


        case_operability.additional_properties = d
        return case_operability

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
