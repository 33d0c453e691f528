from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.spectrum_type_2_kind import SpectrumType2Kind
from ..types import UNSET, Unset






T = TypeVar("T", bound="SpectrumType2")



@_attrs_define
class SpectrumType2:
    """ 
        Attributes:
            kind (SpectrumType2Kind):
            height_m (float | Unset):
     """

    kind: SpectrumType2Kind
    height_m: float | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        height_m = self.height_m


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "kind": kind,
        })
        if height_m is not UNSET:
            field_dict["height_m"] = height_m

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = SpectrumType2Kind(d.pop("kind"))




        height_m = d.pop("height_m", UNSET)

        spectrum_type_2 = cls(
            kind=kind,
            height_m=height_m,
        )


        spectrum_type_2.additional_properties = d
        return spectrum_type_2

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
