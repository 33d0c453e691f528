from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.convention import Convention






T = TypeVar("T", bound="FileConventions")



@_attrs_define
class FileConventions:
    """ How a file's wind, wave and current directions are written; every answer names them.

        Attributes:
            current (Convention): Whether a file's directions say where a load comes from or where it goes.
            waves (Convention): Whether a file's directions say where a load comes from or where it goes.
            wind (Convention): Whether a file's directions say where a load comes from or where it goes.
     """

    current: Convention
    waves: Convention
    wind: Convention
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        current = self.current.value

        waves = self.waves.value

        wind = self.wind.value


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "current": current,
            "waves": waves,
            "wind": wind,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        current = Convention(d.pop("current"))




        waves = Convention(d.pop("waves"))




        wind = Convention(d.pop("wind"))




        file_conventions = cls(
            current=current,
            waves=waves,
            wind=wind,
        )


        file_conventions.additional_properties = d
        return file_conventions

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
