from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.window import Window





T = TypeVar("T", bound="BestHeadingFailure")



@_attrs_define
class BestHeadingFailure:
    """ 
        Attributes:
            by_month (list[float | None]):
            heading_deg (list[float | None]): The heading chosen per step (deg), null where skipped.
            window_curve (list[Window]): The weather-window curve: windows of each of [`WINDOW_CURVE_HOURS`].
            workable_share (float):
            group (str):
            windows (None | Unset | Window):
     """

    by_month: list[float | None]
    heading_deg: list[float | None]
    window_curve: list[Window]
    workable_share: float
    group: str
    windows: None | Unset | Window = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.window import Window # noqa: PLC0415
        by_month = []
        for by_month_item_data in self.by_month:
            by_month_item: float | None
            by_month_item = by_month_item_data
            by_month.append(by_month_item)



        heading_deg = []
        for heading_deg_item_data in self.heading_deg:
            heading_deg_item: float | None
            heading_deg_item = heading_deg_item_data
            heading_deg.append(heading_deg_item)



        window_curve = []
        for window_curve_item_data in self.window_curve:
            window_curve_item = window_curve_item_data.to_dict()
            window_curve.append(window_curve_item)



        workable_share = self.workable_share

        group = self.group

        windows: dict[str, Any] | None | Unset
        if isinstance(self.windows, Unset):
            windows = UNSET
        elif isinstance(self.windows, Window):
            windows = self.windows.to_dict()
        else:
            windows = self.windows


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "by_month": by_month,
            "heading_deg": heading_deg,
            "window_curve": window_curve,
            "workable_share": workable_share,
            "group": group,
        })
        if windows is not UNSET:
            field_dict["windows"] = windows

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.window import Window # noqa: PLC0415
        d = dict(src_dict)
        by_month = []
        _by_month = d.pop("by_month")
        for by_month_item_data in (_by_month):
            def _parse_by_month_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            by_month_item = _parse_by_month_item(by_month_item_data)

            by_month.append(by_month_item)


        heading_deg = []
        _heading_deg = d.pop("heading_deg")
        for heading_deg_item_data in (_heading_deg):
            def _parse_heading_deg_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            heading_deg_item = _parse_heading_deg_item(heading_deg_item_data)

            heading_deg.append(heading_deg_item)


        window_curve = []
        _window_curve = d.pop("window_curve")
        for window_curve_item_data in (_window_curve):
            window_curve_item = Window.from_dict(window_curve_item_data)



            window_curve.append(window_curve_item)


        workable_share = d.pop("workable_share")

        group = d.pop("group")

        def _parse_windows(data: object) -> None | Unset | Window:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                windows_type_0 = Window.from_dict(data)



                return windows_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | Window, data)

        windows = _parse_windows(d.pop("windows", UNSET))


        best_heading_failure = cls(
            by_month=by_month,
            heading_deg=heading_deg,
            window_curve=window_curve,
            workable_share=workable_share,
            group=group,
            windows=windows,
        )


        best_heading_failure.additional_properties = d
        return best_heading_failure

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
