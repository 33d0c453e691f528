from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.dynamic_factors import DynamicFactors
  from ..models.level_1_report import Level1Report
  from ..models.load_comparison import LoadComparison





T = TypeVar("T", bound="Level2Report")



@_attrs_define
class Level2Report:
    """ The `dpcap level2` JSON.

        Attributes:
            comparison (list[LoadComparison]): The loads per direction at Level 1's B and, where the vessel has failure
                cases, D.
            directions_deg (list[float]): Directions of the comparison's lists, deg (those of the capability).
            dynamic_factors (DynamicFactors): The dynamic factor per load type.
            from_tables (list[str]): The loads taken from the vessel's tables; the others are Level 1's formulas.
            level1 (Level1Report): The whole Level 1 result (the `dpcap level1` and `GET /api/v1/vessels/{name}/level1`
                JSON).
            level2 (Level1Report): The whole Level 1 result (the `dpcap level1` and `GET /api/v1/vessels/{name}/level1`
                JSON).
            notation (str): e.g. "DP capability-L2(10, 8, 7, 5)"
            source (str): Where the coefficients come from, as the vessel file says.
            vessel (str):
     """

    comparison: list[LoadComparison]
    directions_deg: list[float]
    dynamic_factors: DynamicFactors
    from_tables: list[str]
    level1: Level1Report
    level2: Level1Report
    notation: str
    source: str
    vessel: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.dynamic_factors import DynamicFactors # noqa: PLC0415
        from ..models.level_1_report import Level1Report # noqa: PLC0415
        from ..models.load_comparison import LoadComparison # noqa: PLC0415
        comparison = []
        for comparison_item_data in self.comparison:
            comparison_item = comparison_item_data.to_dict()
            comparison.append(comparison_item)



        directions_deg = self.directions_deg



        dynamic_factors = self.dynamic_factors.to_dict()

        from_tables = self.from_tables



        level1 = self.level1.to_dict()

        level2 = self.level2.to_dict()

        notation = self.notation

        source = self.source

        vessel = self.vessel


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "comparison": comparison,
            "directions_deg": directions_deg,
            "dynamic_factors": dynamic_factors,
            "from_tables": from_tables,
            "level1": level1,
            "level2": level2,
            "notation": notation,
            "source": source,
            "vessel": vessel,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.dynamic_factors import DynamicFactors # noqa: PLC0415
        from ..models.level_1_report import Level1Report # noqa: PLC0415
        from ..models.load_comparison import LoadComparison # noqa: PLC0415
        d = dict(src_dict)
        comparison = []
        _comparison = d.pop("comparison")
        for comparison_item_data in (_comparison):
            comparison_item = LoadComparison.from_dict(comparison_item_data)



            comparison.append(comparison_item)


        directions_deg = cast(list[float], d.pop("directions_deg"))


        dynamic_factors = DynamicFactors.from_dict(d.pop("dynamic_factors"))




        from_tables = cast(list[str], d.pop("from_tables"))


        level1 = Level1Report.from_dict(d.pop("level1"))




        level2 = Level1Report.from_dict(d.pop("level2"))




        notation = d.pop("notation")

        source = d.pop("source")

        vessel = d.pop("vessel")

        level_2_report = cls(
            comparison=comparison,
            directions_deg=directions_deg,
            dynamic_factors=dynamic_factors,
            from_tables=from_tables,
            level1=level1,
            level2=level2,
            notation=notation,
            source=source,
            vessel=vessel,
        )


        level_2_report.additional_properties = d
        return level_2_report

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
