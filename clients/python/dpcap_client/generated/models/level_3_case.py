from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Level3Case")



@_attrs_define
class Level3Case:
    """ One Level 3 run: a mean wind speed (m/s) from a direction (deg), a seed, and the redundancy
    group lost (none: intact).

        Attributes:
            direction_deg (float):
            seed (int):
            wind_mps (float):
            group (None | str | Unset):
     """

    direction_deg: float
    seed: int
    wind_mps: float
    group: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        direction_deg = self.direction_deg

        seed = self.seed

        wind_mps = self.wind_mps

        group: None | str | Unset
        if isinstance(self.group, Unset):
            group = UNSET
        else:
            group = self.group


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "direction_deg": direction_deg,
            "seed": seed,
            "wind_mps": wind_mps,
        })
        if group is not UNSET:
            field_dict["group"] = group

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        direction_deg = d.pop("direction_deg")

        seed = d.pop("seed")

        wind_mps = d.pop("wind_mps")

        def _parse_group(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        group = _parse_group(d.pop("group", UNSET))


        level_3_case = cls(
            direction_deg=direction_deg,
            seed=seed,
            wind_mps=wind_mps,
            group=group,
        )


        level_3_case.additional_properties = d
        return level_3_case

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
