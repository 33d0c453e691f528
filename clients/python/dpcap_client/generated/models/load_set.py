from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="LoadSet")



@_attrs_define
class LoadSet:
    """ One load set, each (Fx N, Fy N, Mz N m) in the body frame.

        Attributes:
            current (list[float]):
            design (list[float]): Each times its factor, summed: what the thrust must balance.
            waves (list[float]):
            wind (list[float]):
     """

    current: list[float]
    design: list[float]
    waves: list[float]
    wind: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        current = self.current



        design = self.design



        waves = self.waves



        wind = self.wind




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "current": current,
            "design": design,
            "waves": waves,
            "wind": wind,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        current = cast(list[float], d.pop("current"))


        design = cast(list[float], d.pop("design"))


        waves = cast(list[float], d.pop("waves"))


        wind = cast(list[float], d.pop("wind"))


        load_set = cls(
            current=current,
            design=design,
            waves=waves,
            wind=wind,
        )


        load_set.additional_properties = d
        return load_set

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
