from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.level_3_condition import Level3Condition
  from ..models.numbers import Numbers
  from ..models.worst_case import WorstCase





T = TypeVar("T", bound="Level3Objective")



@_attrs_define
class Level3Objective:
    """ A variant's DNV-ST-0111 Level 3, as `dpcap level3` writes these fields: the notation, the
    numbers, the intact condition's DP number and limiting wind per direction, the worst case,
    and the runs it took.

        Attributes:
            intact (Level3Condition): One condition over all directions.
            notation (str):
            numbers (Numbers): A, B, C, D of the notation (C, D null when NA).
            runs (int): Time-domain runs simulated, and their simulated time, s.
            simulated_s (float):
            worst_case (None | Unset | WorstCase):
     """

    intact: Level3Condition
    notation: str
    numbers: Numbers
    runs: int
    simulated_s: float
    worst_case: None | Unset | WorstCase = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.level_3_condition import Level3Condition # noqa: PLC0415
        from ..models.numbers import Numbers # noqa: PLC0415
        from ..models.worst_case import WorstCase # noqa: PLC0415
        intact = self.intact.to_dict()

        notation = self.notation

        numbers = self.numbers.to_dict()

        runs = self.runs

        simulated_s = self.simulated_s

        worst_case: dict[str, Any] | None | Unset
        if isinstance(self.worst_case, Unset):
            worst_case = UNSET
        elif isinstance(self.worst_case, WorstCase):
            worst_case = self.worst_case.to_dict()
        else:
            worst_case = self.worst_case


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "intact": intact,
            "notation": notation,
            "numbers": numbers,
            "runs": runs,
            "simulated_s": simulated_s,
        })
        if worst_case is not UNSET:
            field_dict["worst_case"] = worst_case

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.level_3_condition import Level3Condition # noqa: PLC0415
        from ..models.numbers import Numbers # noqa: PLC0415
        from ..models.worst_case import WorstCase # noqa: PLC0415
        d = dict(src_dict)
        intact = Level3Condition.from_dict(d.pop("intact"))




        notation = d.pop("notation")

        numbers = Numbers.from_dict(d.pop("numbers"))




        runs = d.pop("runs")

        simulated_s = d.pop("simulated_s")

        def _parse_worst_case(data: object) -> None | Unset | WorstCase:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                worst_case_type_0 = WorstCase.from_dict(data)



                return worst_case_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | WorstCase, data)

        worst_case = _parse_worst_case(d.pop("worst_case", UNSET))


        level_3_objective = cls(
            intact=intact,
            notation=notation,
            numbers=numbers,
            runs=runs,
            simulated_s=simulated_s,
            worst_case=worst_case,
        )


        level_3_objective.additional_properties = d
        return level_3_objective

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
