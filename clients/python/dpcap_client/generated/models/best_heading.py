from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.best_heading_case import BestHeadingCase
  from ..models.best_heading_failure import BestHeadingFailure





T = TypeVar("T", bound="BestHeading")



@_attrs_define
class BestHeading:
    """ The best-heading policy per condition.

        Attributes:
            failures (list[BestHeadingFailure]):
            headings_deg (list[float]): The headings it chose from (all, or a sector's).
            intact (BestHeadingCase): One condition at the best heading each hour.
            worst_case (BestHeadingCase | None | Unset):
     """

    failures: list[BestHeadingFailure]
    headings_deg: list[float]
    intact: BestHeadingCase
    worst_case: BestHeadingCase | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.best_heading_case import BestHeadingCase # noqa: PLC0415
        from ..models.best_heading_failure import BestHeadingFailure # noqa: PLC0415
        failures = []
        for failures_item_data in self.failures:
            failures_item = failures_item_data.to_dict()
            failures.append(failures_item)



        headings_deg = self.headings_deg



        intact = self.intact.to_dict()

        worst_case: dict[str, Any] | None | Unset
        if isinstance(self.worst_case, Unset):
            worst_case = UNSET
        elif isinstance(self.worst_case, BestHeadingCase):
            worst_case = self.worst_case.to_dict()
        else:
            worst_case = self.worst_case


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "failures": failures,
            "headings_deg": headings_deg,
            "intact": intact,
        })
        if worst_case is not UNSET:
            field_dict["worst_case"] = worst_case

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.best_heading_case import BestHeadingCase # noqa: PLC0415
        from ..models.best_heading_failure import BestHeadingFailure # noqa: PLC0415
        d = dict(src_dict)
        failures = []
        _failures = d.pop("failures")
        for failures_item_data in (_failures):
            failures_item = BestHeadingFailure.from_dict(failures_item_data)



            failures.append(failures_item)


        headings_deg = cast(list[float], d.pop("headings_deg"))


        intact = BestHeadingCase.from_dict(d.pop("intact"))




        def _parse_worst_case(data: object) -> BestHeadingCase | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                worst_case_type_0 = BestHeadingCase.from_dict(data)



                return worst_case_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BestHeadingCase | None | Unset, data)

        worst_case = _parse_worst_case(d.pop("worst_case", UNSET))


        best_heading = cls(
            failures=failures,
            headings_deg=headings_deg,
            intact=intact,
            worst_case=worst_case,
        )


        best_heading.additional_properties = d
        return best_heading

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
