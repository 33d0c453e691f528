from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.spectrum_type_0_kind import SpectrumType0Kind
from ..types import UNSET, Unset






T = TypeVar("T", bound="SpectrumType0")



@_attrs_define
class SpectrumType0:
    """ 
        Attributes:
            kind (SpectrumType0Kind):
            kappa (float | Unset):
            length_m (float | Unset):
     """

    kind: SpectrumType0Kind
    kappa: float | Unset = UNSET
    length_m: float | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        kappa = self.kappa

        length_m = self.length_m


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "kind": kind,
        })
        if kappa is not UNSET:
            field_dict["kappa"] = kappa
        if length_m is not UNSET:
            field_dict["length_m"] = length_m

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = SpectrumType0Kind(d.pop("kind"))




        kappa = d.pop("kappa", UNSET)

        length_m = d.pop("length_m", UNSET)

        spectrum_type_0 = cls(
            kind=kind,
            kappa=kappa,
            length_m=length_m,
        )


        spectrum_type_0.additional_properties = d
        return spectrum_type_0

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
