from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.load_set import LoadSet





T = TypeVar("T", bound="LoadComparison")



@_attrs_define
class LoadComparison:
    """ Level 1's and Level 2's loads per direction at the sea of one of Level 1's numbers.

        Attributes:
            current_mps (float):
            dp_number (int):
            hs_m (float):
            level1 (list[LoadSet]):
            level2 (list[LoadSet]):
            number (str): "B" (intact, all headings) or "D" (worst case single failure, all headings).
            tp_s (float):
            wind_mps (float):
     """

    current_mps: float
    dp_number: int
    hs_m: float
    level1: list[LoadSet]
    level2: list[LoadSet]
    number: str
    tp_s: float
    wind_mps: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.load_set import LoadSet # noqa: PLC0415
        current_mps = self.current_mps

        dp_number = self.dp_number

        hs_m = self.hs_m

        level1 = []
        for level1_item_data in self.level1:
            level1_item = level1_item_data.to_dict()
            level1.append(level1_item)



        level2 = []
        for level2_item_data in self.level2:
            level2_item = level2_item_data.to_dict()
            level2.append(level2_item)



        number = self.number

        tp_s = self.tp_s

        wind_mps = self.wind_mps


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "current_mps": current_mps,
            "dp_number": dp_number,
            "hs_m": hs_m,
            "level1": level1,
            "level2": level2,
            "number": number,
            "tp_s": tp_s,
            "wind_mps": wind_mps,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.load_set import LoadSet # noqa: PLC0415
        d = dict(src_dict)
        current_mps = d.pop("current_mps")

        dp_number = d.pop("dp_number")

        hs_m = d.pop("hs_m")

        level1 = []
        _level1 = d.pop("level1")
        for level1_item_data in (_level1):
            level1_item = LoadSet.from_dict(level1_item_data)



            level1.append(level1_item)


        level2 = []
        _level2 = d.pop("level2")
        for level2_item_data in (_level2):
            level2_item = LoadSet.from_dict(level2_item_data)



            level2.append(level2_item)


        number = d.pop("number")

        tp_s = d.pop("tp_s")

        wind_mps = d.pop("wind_mps")

        load_comparison = cls(
            current_mps=current_mps,
            dp_number=dp_number,
            hs_m=hs_m,
            level1=level1,
            level2=level2,
            number=number,
            tp_s=tp_s,
            wind_mps=wind_mps,
        )


        load_comparison.additional_properties = d
        return load_comparison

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
