from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.tornado_bar import TornadoBar





T = TypeVar("T", bound="Tornado")



@_attrs_define
class Tornado:
    """ The capability figure at the base design and each axis's bar, the widest swing first.

        Attributes:
            bars (list[TornadoBar]):
            base_mps (float | None | Unset): The base design's figure, in the report's `figure.unit` (m/s but for
                operability's
                share; the name is Level 1's).
     """

    bars: list[TornadoBar]
    base_mps: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.tornado_bar import TornadoBar # noqa: PLC0415
        bars = []
        for bars_item_data in self.bars:
            bars_item = bars_item_data.to_dict()
            bars.append(bars_item)



        base_mps: float | None | Unset
        if isinstance(self.base_mps, Unset):
            base_mps = UNSET
        else:
            base_mps = self.base_mps


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "bars": bars,
        })
        if base_mps is not UNSET:
            field_dict["base_mps"] = base_mps

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.tornado_bar import TornadoBar # noqa: PLC0415
        d = dict(src_dict)
        bars = []
        _bars = d.pop("bars")
        for bars_item_data in (_bars):
            bars_item = TornadoBar.from_dict(bars_item_data)



            bars.append(bars_item)


        def _parse_base_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        base_mps = _parse_base_mps(d.pop("base_mps", UNSET))


        tornado = cls(
            bars=bars,
            base_mps=base_mps,
        )


        tornado.additional_properties = d
        return tornado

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
