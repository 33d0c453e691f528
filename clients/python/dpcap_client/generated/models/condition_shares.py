from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="ConditionShares")



@_attrs_define
class ConditionShares:
    """ One condition's workable share, 0 to 1: at the best heading each hour (or cell), and at each
    fixed heading (the objective's `headings_deg`).

        Attributes:
            best_heading (float):
            per_heading (list[float]):
     """

    best_heading: float
    per_heading: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        best_heading = self.best_heading

        per_heading = self.per_heading




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "best_heading": best_heading,
            "per_heading": per_heading,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        best_heading = d.pop("best_heading")

        per_heading = cast(list[float], d.pop("per_heading"))


        condition_shares = cls(
            best_heading=best_heading,
            per_heading=per_heading,
        )


        condition_shares.additional_properties = d
        return condition_shares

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
