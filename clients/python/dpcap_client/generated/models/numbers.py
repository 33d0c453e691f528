from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Numbers")



@_attrs_define
class Numbers:
    """ A, B, C, D of the notation (C, D null when NA).

        Attributes:
            a (int):
            b (int):
            c (int | None | Unset):
            d (int | None | Unset):
     """

    a: int
    b: int
    c: int | None | Unset = UNSET
    d: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        a = self.a

        b = self.b

        c: int | None | Unset
        if isinstance(self.c, Unset):
            c = UNSET
        else:
            c = self.c

        d: int | None | Unset
        if isinstance(self.d, Unset):
            d = UNSET
        else:
            d = self.d


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "A": a,
            "B": b,
        })
        if c is not UNSET:
            field_dict["C"] = c
        if d is not UNSET:
            field_dict["D"] = d

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        a = d.pop("A")

        b = d.pop("B")

        def _parse_c(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        c = _parse_c(d.pop("C", UNSET))


        def _parse_d(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        d = _parse_d(d.pop("D", UNSET))


        numbers = cls(
            a=a,
            b=b,
            c=c,
            d=d,
        )


        numbers.additional_properties = d
        return numbers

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
