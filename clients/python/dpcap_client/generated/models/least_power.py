from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="LeastPower")



@_attrs_define
class LeastPower:
    """ The variant of least installed power that meets the target, over every axis.

        Attributes:
            meeting (int): Variants that meet the target.
            installed_power_kw (float | None | Unset):
            reason (None | str | Unset):
            variant (int | None | Unset): Its index in the study (null where no variant meets the target).
     """

    meeting: int
    installed_power_kw: float | None | Unset = UNSET
    reason: None | str | Unset = UNSET
    variant: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        meeting = self.meeting

        installed_power_kw: float | None | Unset
        if isinstance(self.installed_power_kw, Unset):
            installed_power_kw = UNSET
        else:
            installed_power_kw = self.installed_power_kw

        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
        else:
            reason = self.reason

        variant: int | None | Unset
        if isinstance(self.variant, Unset):
            variant = UNSET
        else:
            variant = self.variant


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "meeting": meeting,
        })
        if installed_power_kw is not UNSET:
            field_dict["installed_power_kw"] = installed_power_kw
        if reason is not UNSET:
            field_dict["reason"] = reason
        if variant is not UNSET:
            field_dict["variant"] = variant

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        meeting = d.pop("meeting")

        def _parse_installed_power_kw(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        installed_power_kw = _parse_installed_power_kw(d.pop("installed_power_kw", UNSET))


        def _parse_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        reason = _parse_reason(d.pop("reason", UNSET))


        def _parse_variant(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        variant = _parse_variant(d.pop("variant", UNSET))


        least_power = cls(
            meeting=meeting,
            installed_power_kw=installed_power_kw,
            reason=reason,
            variant=variant,
        )


        least_power.additional_properties = d
        return least_power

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
