from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.site_worst_case import SiteWorstCase





T = TypeVar("T", bound="Level2SiteObjective")



@_attrs_define
class Level2SiteObjective:
    """ A variant's limiting winds at the site per direction (m/s, full scale), as `dpcap site`.

        Attributes:
            intact (list[float]):
            strongest_wind_mps (float): The relation's strongest wind: a direction holding it reports it.
            worst_case (None | SiteWorstCase | Unset):
     """

    intact: list[float]
    strongest_wind_mps: float
    worst_case: None | SiteWorstCase | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.site_worst_case import SiteWorstCase # noqa: PLC0415
        intact = self.intact



        strongest_wind_mps = self.strongest_wind_mps

        worst_case: dict[str, Any] | None | Unset
        if isinstance(self.worst_case, Unset):
            worst_case = UNSET
        elif isinstance(self.worst_case, SiteWorstCase):
            worst_case = self.worst_case.to_dict()
        else:
            worst_case = self.worst_case


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "intact": intact,
            "strongest_wind_mps": strongest_wind_mps,
        })
        if worst_case is not UNSET:
            field_dict["worst_case"] = worst_case

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.site_worst_case import SiteWorstCase # noqa: PLC0415
        d = dict(src_dict)
        intact = cast(list[float], d.pop("intact"))


        strongest_wind_mps = d.pop("strongest_wind_mps")

        def _parse_worst_case(data: object) -> None | SiteWorstCase | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                worst_case_type_0 = SiteWorstCase.from_dict(data)



                return worst_case_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SiteWorstCase | Unset, data)

        worst_case = _parse_worst_case(d.pop("worst_case", UNSET))


        level_2_site_objective = cls(
            intact=intact,
            strongest_wind_mps=strongest_wind_mps,
            worst_case=worst_case,
        )


        level_2_site_objective.additional_properties = d
        return level_2_site_objective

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
