from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="Windows")



@_attrs_define
class Windows:
    """ Weather windows of one length, per heading.

        Attributes:
            duration_h (float):
            p50_wait_h (list[float | None]):
            p90_wait_h (list[float | None]):
            start_share (list[float]):
     """

    duration_h: float
    p50_wait_h: list[float | None]
    p90_wait_h: list[float | None]
    start_share: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        duration_h = self.duration_h

        p50_wait_h = []
        for p50_wait_h_item_data in self.p50_wait_h:
            p50_wait_h_item: float | None
            p50_wait_h_item = p50_wait_h_item_data
            p50_wait_h.append(p50_wait_h_item)



        p90_wait_h = []
        for p90_wait_h_item_data in self.p90_wait_h:
            p90_wait_h_item: float | None
            p90_wait_h_item = p90_wait_h_item_data
            p90_wait_h.append(p90_wait_h_item)



        start_share = self.start_share




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "duration_h": duration_h,
            "p50_wait_h": p50_wait_h,
            "p90_wait_h": p90_wait_h,
            "start_share": start_share,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        duration_h = d.pop("duration_h")

        p50_wait_h = []
        _p50_wait_h = d.pop("p50_wait_h")
        for p50_wait_h_item_data in (_p50_wait_h):
            def _parse_p50_wait_h_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            p50_wait_h_item = _parse_p50_wait_h_item(p50_wait_h_item_data)

            p50_wait_h.append(p50_wait_h_item)


        p90_wait_h = []
        _p90_wait_h = d.pop("p90_wait_h")
        for p90_wait_h_item_data in (_p90_wait_h):
            def _parse_p90_wait_h_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            p90_wait_h_item = _parse_p90_wait_h_item(p90_wait_h_item_data)

            p90_wait_h.append(p90_wait_h_item)


        start_share = cast(list[float], d.pop("start_share"))


        windows = cls(
            duration_h=duration_h,
            p50_wait_h=p50_wait_h,
            p90_wait_h=p90_wait_h,
            start_share=start_share,
        )


        windows.additional_properties = d
        return windows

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
