from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.direction_detail import DirectionDetail





T = TypeVar("T", bound="Case")



@_attrs_define
class Case:
    """ One condition (intact, or a group lost) over all directions.

        Attributes:
            details (list[DirectionDetail]): Per direction, at the limit (Tables A-7 to A-10).
            dp_number (list[int]):
            limit_wind_mps (list[float]):
     """

    details: list[DirectionDetail]
    dp_number: list[int]
    limit_wind_mps: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.direction_detail import DirectionDetail # noqa: PLC0415
        details = []
        for details_item_data in self.details:
            details_item = details_item_data.to_dict()
            details.append(details_item)



        dp_number = self.dp_number



        limit_wind_mps = self.limit_wind_mps




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "details": details,
            "dp_number": dp_number,
            "limit_wind_mps": limit_wind_mps,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.direction_detail import DirectionDetail # noqa: PLC0415
        d = dict(src_dict)
        details = []
        _details = d.pop("details")
        for details_item_data in (_details):
            details_item = DirectionDetail.from_dict(details_item_data)



            details.append(details_item)


        dp_number = cast(list[int], d.pop("dp_number"))


        limit_wind_mps = cast(list[float], d.pop("limit_wind_mps"))


        case = cls(
            details=details,
            dp_number=dp_number,
            limit_wind_mps=limit_wind_mps,
        )


        case.additional_properties = d
        return case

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
