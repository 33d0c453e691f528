from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="TornadoBar")



@_attrs_define
class TornadoBar:
    """ One axis's bar of a tornado chart: the capability figure with the axis at its least and its
    greatest value, the others at the base design's.

        Attributes:
            high_value (float):
            low_value (float):
            path (str):
            high_mps (float | None | Unset):
            low_mps (float | None | Unset): The study's figure (in its `figure.unit`: m/s, or operability's share) at the
                low and
                high value (null where that variant failed).
            swing_mps (float | None | Unset): The greater of the two changes from the base (the figure's unit): what orders
                the bars.
     """

    high_value: float
    low_value: float
    path: str
    high_mps: float | None | Unset = UNSET
    low_mps: float | None | Unset = UNSET
    swing_mps: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        high_value = self.high_value

        low_value = self.low_value

        path = self.path

        high_mps: float | None | Unset
        if isinstance(self.high_mps, Unset):
            high_mps = UNSET
        else:
            high_mps = self.high_mps

        low_mps: float | None | Unset
        if isinstance(self.low_mps, Unset):
            low_mps = UNSET
        else:
            low_mps = self.low_mps

        swing_mps: float | None | Unset
        if isinstance(self.swing_mps, Unset):
            swing_mps = UNSET
        else:
            swing_mps = self.swing_mps


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "high_value": high_value,
            "low_value": low_value,
            "path": path,
        })
        if high_mps is not UNSET:
            field_dict["high_mps"] = high_mps
        if low_mps is not UNSET:
            field_dict["low_mps"] = low_mps
        if swing_mps is not UNSET:
            field_dict["swing_mps"] = swing_mps

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        high_value = d.pop("high_value")

        low_value = d.pop("low_value")

        path = d.pop("path")

        def _parse_high_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        high_mps = _parse_high_mps(d.pop("high_mps", UNSET))


        def _parse_low_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        low_mps = _parse_low_mps(d.pop("low_mps", UNSET))


        def _parse_swing_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        swing_mps = _parse_swing_mps(d.pop("swing_mps", UNSET))


        tornado_bar = cls(
            high_value=high_value,
            low_value=low_value,
            path=path,
            high_mps=high_mps,
            low_mps=low_mps,
            swing_mps=swing_mps,
        )


        tornado_bar.additional_properties = d
        return tornado_bar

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
