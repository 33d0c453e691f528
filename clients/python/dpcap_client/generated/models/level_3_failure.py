from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.failure_outcome import FailureOutcome





T = TypeVar("T", bound="Level3Failure")



@_attrs_define
class Level3Failure:
    """ 
        Attributes:
            dp_number (list[int]):
            group (str):
            limit_wind_mps (list[float]):
            transients (list[FailureOutcome | None]): Per direction, the worst realisation's transient at the limit.
     """

    dp_number: list[int]
    group: str
    limit_wind_mps: list[float]
    transients: list[FailureOutcome | None]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.failure_outcome import FailureOutcome # noqa: PLC0415
        dp_number = self.dp_number



        group = self.group

        limit_wind_mps = self.limit_wind_mps



        transients = []
        for transients_item_data in self.transients:
            transients_item: dict[str, Any] | None
            if isinstance(transients_item_data, FailureOutcome):
                transients_item = transients_item_data.to_dict()
            else:
                transients_item = transients_item_data
            transients.append(transients_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "dp_number": dp_number,
            "group": group,
            "limit_wind_mps": limit_wind_mps,
            "transients": transients,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.failure_outcome import FailureOutcome # noqa: PLC0415
        d = dict(src_dict)
        dp_number = cast(list[int], d.pop("dp_number"))


        group = d.pop("group")

        limit_wind_mps = cast(list[float], d.pop("limit_wind_mps"))


        transients = []
        _transients = d.pop("transients")
        for transients_item_data in (_transients):
            def _parse_transients_item(data: object) -> FailureOutcome | None:
                if data is None:
                    return data
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    transients_item_type_0 = FailureOutcome.from_dict(data)



                    return transients_item_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                return cast(FailureOutcome | None, data)

            transients_item = _parse_transients_item(transients_item_data)

            transients.append(transients_item)


        level_3_failure = cls(
            dp_number=dp_number,
            group=group,
            limit_wind_mps=limit_wind_mps,
            transients=transients,
        )


        level_3_failure.additional_properties = d
        return level_3_failure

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
