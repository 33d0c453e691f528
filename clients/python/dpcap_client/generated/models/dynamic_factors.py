from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="DynamicFactors")



@_attrs_define
class DynamicFactors:
    """ The dynamic factor per load type.

        Attributes:
            current (float | Unset):  Default: 1.25.
            waves (float | Unset):  Default: 1.25.
            wind (float | Unset):  Default: 1.25.
     """

    current: float | Unset = 1.25
    waves: float | Unset = 1.25
    wind: float | Unset = 1.25





    def to_dict(self) -> dict[str, Any]:
        current = self.current

        waves = self.waves

        wind = self.wind


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if current is not UNSET:
            field_dict["current"] = current
        if waves is not UNSET:
            field_dict["waves"] = waves
        if wind is not UNSET:
            field_dict["wind"] = wind

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        current = d.pop("current", UNSET)

        waves = d.pop("waves", UNSET)

        wind = d.pop("wind", UNSET)

        dynamic_factors = cls(
            current=current,
            waves=waves,
            wind=wind,
        )

        return dynamic_factors

