from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Window")



@_attrs_define
class Window:
    """ Weather windows of one length for one policy.

        Attributes:
            duration_h (float):
            start_share (float): Share of the start times a window fits after that begin one.
            p50_wait_h (float | None | Unset): Median and 90th percentile of the wait for a window's start from any hour, h;
                null
                where that share of the hours never sees one.
            p90_wait_h (float | None | Unset):
     """

    duration_h: float
    start_share: float
    p50_wait_h: float | None | Unset = UNSET
    p90_wait_h: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        duration_h = self.duration_h

        start_share = self.start_share

        p50_wait_h: float | None | Unset
        if isinstance(self.p50_wait_h, Unset):
            p50_wait_h = UNSET
        else:
            p50_wait_h = self.p50_wait_h

        p90_wait_h: float | None | Unset
        if isinstance(self.p90_wait_h, Unset):
            p90_wait_h = UNSET
        else:
            p90_wait_h = self.p90_wait_h


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "duration_h": duration_h,
            "start_share": start_share,
        })
        if p50_wait_h is not UNSET:
            field_dict["p50_wait_h"] = p50_wait_h
        if p90_wait_h is not UNSET:
            field_dict["p90_wait_h"] = p90_wait_h

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        duration_h = d.pop("duration_h")

        start_share = d.pop("start_share")

        def _parse_p50_wait_h(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        p50_wait_h = _parse_p50_wait_h(d.pop("p50_wait_h", UNSET))


        def _parse_p90_wait_h(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        p90_wait_h = _parse_p90_wait_h(d.pop("p90_wait_h", UNSET))


        window = cls(
            duration_h=duration_h,
            start_share=start_share,
            p50_wait_h=p50_wait_h,
            p90_wait_h=p90_wait_h,
        )


        window.additional_properties = d
        return window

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
