from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.condition_shares import ConditionShares
  from ..models.group_shares import GroupShares





T = TypeVar("T", bound="OperabilityObjective")



@_attrs_define
class OperabilityObjective:
    """ A variant's operability: the shares `dpcap operability` reports, per condition.

        Attributes:
            failures (list[GroupShares]): Per redundancy group lost (with `failures`).
            intact (ConditionShares): One condition's workable share, 0 to 1: at the best heading each hour (or cell), and
                at each
                fixed heading (the objective's `headings_deg`).
            worst_case (ConditionShares | None | Unset):
     """

    failures: list[GroupShares]
    intact: ConditionShares
    worst_case: ConditionShares | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.condition_shares import ConditionShares # noqa: PLC0415
        from ..models.group_shares import GroupShares # noqa: PLC0415
        failures = []
        for failures_item_data in self.failures:
            failures_item = failures_item_data.to_dict()
            failures.append(failures_item)



        intact = self.intact.to_dict()

        worst_case: dict[str, Any] | None | Unset
        if isinstance(self.worst_case, Unset):
            worst_case = UNSET
        elif isinstance(self.worst_case, ConditionShares):
            worst_case = self.worst_case.to_dict()
        else:
            worst_case = self.worst_case


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "failures": failures,
            "intact": intact,
        })
        if worst_case is not UNSET:
            field_dict["worst_case"] = worst_case

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.condition_shares import ConditionShares # noqa: PLC0415
        from ..models.group_shares import GroupShares # noqa: PLC0415
        d = dict(src_dict)
        failures = []
        _failures = d.pop("failures")
        for failures_item_data in (_failures):
            failures_item = GroupShares.from_dict(failures_item_data)



            failures.append(failures_item)


        intact = ConditionShares.from_dict(d.pop("intact"))




        def _parse_worst_case(data: object) -> ConditionShares | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                worst_case_type_0 = ConditionShares.from_dict(data)



                return worst_case_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ConditionShares | None | Unset, data)

        worst_case = _parse_worst_case(d.pop("worst_case", UNSET))


        operability_objective = cls(
            failures=failures,
            intact=intact,
            worst_case=worst_case,
        )


        operability_objective.additional_properties = d
        return operability_objective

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
