from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.wave_spectrum_type_1_kind import WaveSpectrumType1Kind
from ..types import UNSET, Unset






T = TypeVar("T", bound="WaveSpectrumType1")



@_attrs_define
class WaveSpectrumType1:
    """ 
        Attributes:
            kind (WaveSpectrumType1Kind):
            gamma (float | Unset): Peak enhancement factor (DNV-RP-C205: 3.3 for the North Sea, 1 = Pierson-Moskowitz).
     """

    kind: WaveSpectrumType1Kind
    gamma: float | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        gamma = self.gamma


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "kind": kind,
        })
        if gamma is not UNSET:
            field_dict["gamma"] = gamma

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = WaveSpectrumType1Kind(d.pop("kind"))




        gamma = d.pop("gamma", UNSET)

        wave_spectrum_type_1 = cls(
            kind=kind,
            gamma=gamma,
        )


        wave_spectrum_type_1.additional_properties = d
        return wave_spectrum_type_1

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
