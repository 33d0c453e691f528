from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.axes import Axes
from ..types import UNSET, Unset






T = TypeVar("T", bound="ExternalForce")



@_attrs_define
class ExternalForce:
    """ A constant force on the vessel (N, N, N m), not multiplied by the dynamic factor: it is the
    operation's own steady load, not the weather's.

        Attributes:
            fx_n (float):
            fy_n (float):
            mz_nm (float):
            axes (Axes | Unset): The axes an external force is given in.
     """

    fx_n: float
    fy_n: float
    mz_nm: float
    axes: Axes | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        fx_n = self.fx_n

        fy_n = self.fy_n

        mz_nm = self.mz_nm

        axes: str | Unset = UNSET
        if not isinstance(self.axes, Unset):
            axes = self.axes.value



        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "fx_n": fx_n,
            "fy_n": fy_n,
            "mz_nm": mz_nm,
        })
        if axes is not UNSET:
            field_dict["axes"] = axes

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        fx_n = d.pop("fx_n")

        fy_n = d.pop("fy_n")

        mz_nm = d.pop("mz_nm")

        _axes = d.pop("axes", UNSET)
        axes: Axes | Unset
        if isinstance(_axes,  Unset):
            axes = UNSET
        else:
            axes = Axes(_axes)




        external_force = cls(
            fx_n=fx_n,
            fy_n=fy_n,
            mz_nm=mz_nm,
            axes=axes,
        )


        external_force.additional_properties = d
        return external_force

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
