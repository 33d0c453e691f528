from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.operability_job_options_headings_deg_type_1 import OperabilityJobOptionsHeadingsDegType1
  from ..models.operability_job_options_site import OperabilityJobOptionsSite





T = TypeVar("T", bound="OperabilityJobOptions")



@_attrs_define
class OperabilityJobOptions:
    """ The question's options (every one has a default).

        Attributes:
            failures (bool | Unset): Every redundancy group's loss and the worst case too. Default: False.
            headings_deg (list[float] | OperabilityJobOptionsHeadingsDegType1 | Unset): Directions the wind comes from, deg:
                a list or {from, to, step} with to >= from
            sector_deg (list[float] | None | Unset): The best heading within [from, to] (deg, clockwise) too.
            site (OperabilityJobOptionsSite | Unset): The factor on the environmental loads (default 1.25) and the edition,
                and a constant
                external force.
            utilisation_limit (float | Unset): Workable where the utilisation is at most this, in (0, 10] (default 1).
                Default: 1.0.
            window_hours (float | None | Unset): A weather window's length, h.
     """

    failures: bool | Unset = False
    headings_deg: list[float] | OperabilityJobOptionsHeadingsDegType1 | Unset = UNSET
    sector_deg: list[float] | None | Unset = UNSET
    site: OperabilityJobOptionsSite | Unset = UNSET
    utilisation_limit: float | Unset = 1.0
    window_hours: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.operability_job_options_headings_deg_type_1 import OperabilityJobOptionsHeadingsDegType1 # noqa: PLC0415
        from ..models.operability_job_options_site import OperabilityJobOptionsSite # noqa: PLC0415
        failures = self.failures

        headings_deg: dict[str, Any] | list[float] | Unset
        if isinstance(self.headings_deg, Unset):
            headings_deg = UNSET
        elif isinstance(self.headings_deg, list):
            headings_deg = self.headings_deg


        else:
            headings_deg = self.headings_deg.to_dict()


        sector_deg: list[float] | None | Unset
        if isinstance(self.sector_deg, Unset):
            sector_deg = UNSET
        elif isinstance(self.sector_deg, list):
            sector_deg = self.sector_deg


        else:
            sector_deg = self.sector_deg

        site: dict[str, Any] | Unset = UNSET
        if not isinstance(self.site, Unset):
            site = self.site.to_dict()

        utilisation_limit = self.utilisation_limit

        window_hours: float | None | Unset
        if isinstance(self.window_hours, Unset):
            window_hours = UNSET
        else:
            window_hours = self.window_hours


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if failures is not UNSET:
            field_dict["failures"] = failures
        if headings_deg is not UNSET:
            field_dict["headings_deg"] = headings_deg
        if sector_deg is not UNSET:
            field_dict["sector_deg"] = sector_deg
        if site is not UNSET:
            field_dict["site"] = site
        if utilisation_limit is not UNSET:
            field_dict["utilisation_limit"] = utilisation_limit
        if window_hours is not UNSET:
            field_dict["window_hours"] = window_hours

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.operability_job_options_headings_deg_type_1 import OperabilityJobOptionsHeadingsDegType1 # noqa: PLC0415
        from ..models.operability_job_options_site import OperabilityJobOptionsSite # noqa: PLC0415
        d = dict(src_dict)
        failures = d.pop("failures", UNSET)

        def _parse_headings_deg(data: object) -> list[float] | OperabilityJobOptionsHeadingsDegType1 | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                headings_deg_type_0 = cast(list[float], data)

                return headings_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            headings_deg_type_1 = OperabilityJobOptionsHeadingsDegType1.from_dict(data)



            return headings_deg_type_1

        headings_deg = _parse_headings_deg(d.pop("headings_deg", UNSET))


        def _parse_sector_deg(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                sector_deg_type_0 = cast(list[float], data)

                return sector_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        sector_deg = _parse_sector_deg(d.pop("sector_deg", UNSET))


        _site = d.pop("site", UNSET)
        site: OperabilityJobOptionsSite | Unset
        if isinstance(_site,  Unset):
            site = UNSET
        else:
            site = OperabilityJobOptionsSite.from_dict(_site)




        utilisation_limit = d.pop("utilisation_limit", UNSET)

        def _parse_window_hours(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        window_hours = _parse_window_hours(d.pop("window_hours", UNSET))


        operability_job_options = cls(
            failures=failures,
            headings_deg=headings_deg,
            sector_deg=sector_deg,
            site=site,
            utilisation_limit=utilisation_limit,
            window_hours=window_hours,
        )

        return operability_job_options

