from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.offsets import Offsets
  from ..models.site_failure import SiteFailure
  from ..models.site_worst_case import SiteWorstCase





T = TypeVar("T", bound="SiteLimits")



@_attrs_define
class SiteLimits:
    """ Limiting winds per direction (wind from, relative to the bow).

        Attributes:
            directions_deg (list[float]):
            failures (list[SiteFailure]):
            intact (list[float]):
            offsets (Offsets): Where the waves and the current come from, relative to the wind (deg, clockwise): 0 and 0 is
                Level 1's collinear weather.
            strongest_wind_mps (float): The relation's strongest wind: a direction holding it reports it.
            worst_case (None | SiteWorstCase | Unset):
     """

    directions_deg: list[float]
    failures: list[SiteFailure]
    intact: list[float]
    offsets: Offsets
    strongest_wind_mps: float
    worst_case: None | SiteWorstCase | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.offsets import Offsets # noqa: PLC0415
        from ..models.site_failure import SiteFailure # noqa: PLC0415
        from ..models.site_worst_case import SiteWorstCase # noqa: PLC0415
        directions_deg = self.directions_deg



        failures = []
        for failures_item_data in self.failures:
            failures_item = failures_item_data.to_dict()
            failures.append(failures_item)



        intact = self.intact



        offsets = self.offsets.to_dict()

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
            "directions_deg": directions_deg,
            "failures": failures,
            "intact": intact,
            "offsets": offsets,
            "strongest_wind_mps": strongest_wind_mps,
        })
        if worst_case is not UNSET:
            field_dict["worst_case"] = worst_case

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.offsets import Offsets # noqa: PLC0415
        from ..models.site_failure import SiteFailure # noqa: PLC0415
        from ..models.site_worst_case import SiteWorstCase # noqa: PLC0415
        d = dict(src_dict)
        directions_deg = cast(list[float], d.pop("directions_deg"))


        failures = []
        _failures = d.pop("failures")
        for failures_item_data in (_failures):
            failures_item = SiteFailure.from_dict(failures_item_data)



            failures.append(failures_item)


        intact = cast(list[float], d.pop("intact"))


        offsets = Offsets.from_dict(d.pop("offsets"))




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


        site_limits = cls(
            directions_deg=directions_deg,
            failures=failures,
            intact=intact,
            offsets=offsets,
            strongest_wind_mps=strongest_wind_mps,
            worst_case=worst_case,
        )


        site_limits.additional_properties = d
        return site_limits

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
