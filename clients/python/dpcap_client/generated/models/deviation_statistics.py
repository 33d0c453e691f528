from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.statistics import Statistics





T = TypeVar("T", bound="DeviationStatistics")



@_attrs_define
class DeviationStatistics:
    """ 
        Attributes:
            heading_deg (Statistics):
            position_m (Statistics):
     """

    heading_deg: Statistics
    position_m: Statistics
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.statistics import Statistics # noqa: PLC0415
        heading_deg = self.heading_deg.to_dict()

        position_m = self.position_m.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "heading_deg": heading_deg,
            "position_m": position_m,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.statistics import Statistics # noqa: PLC0415
        d = dict(src_dict)
        heading_deg = Statistics.from_dict(d.pop("heading_deg"))




        position_m = Statistics.from_dict(d.pop("position_m"))




        deviation_statistics = cls(
            heading_deg=heading_deg,
            position_m=position_m,
        )


        deviation_statistics.additional_properties = d
        return deviation_statistics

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
