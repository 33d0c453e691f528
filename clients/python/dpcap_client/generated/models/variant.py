from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.level_1_objective import Level1Objective
  from ..models.level_2_site_objective import Level2SiteObjective
  from ..models.level_3_objective import Level3Objective
  from ..models.operability_objective import OperabilityObjective
  from ..models.variant_values import VariantValues





T = TypeVar("T", bound="Variant")



@_attrs_define
class Variant:
    """ One variant: its values, what it installs, and its objective or why it has none.

        Attributes:
            status (str): `ok`, or why the variant has no result (the vessel validation's message).
            values (VariantValues): Path to value, the links' too.
            installed_power_kw (float | None | Unset): The thrusters' installed power, kW (those that give one); null where
                the variant is not
                a vessel (its values failed validation).
            installed_thrust_n (float | None | Unset): The thrusters' nominal thrust ahead, summed, N (null where the
                variant failed).
            level1 (Level1Objective | None | Unset):
            level2_site (Level2SiteObjective | None | Unset):
            level3 (Level3Objective | None | Unset):
            operability (None | OperabilityObjective | Unset):
     """

    status: str
    values: VariantValues
    installed_power_kw: float | None | Unset = UNSET
    installed_thrust_n: float | None | Unset = UNSET
    level1: Level1Objective | None | Unset = UNSET
    level2_site: Level2SiteObjective | None | Unset = UNSET
    level3: Level3Objective | None | Unset = UNSET
    operability: None | OperabilityObjective | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.level_1_objective import Level1Objective # noqa: PLC0415
        from ..models.level_2_site_objective import Level2SiteObjective # noqa: PLC0415
        from ..models.level_3_objective import Level3Objective # noqa: PLC0415
        from ..models.operability_objective import OperabilityObjective # noqa: PLC0415
        from ..models.variant_values import VariantValues # noqa: PLC0415
        status = self.status

        values = self.values.to_dict()

        installed_power_kw: float | None | Unset
        if isinstance(self.installed_power_kw, Unset):
            installed_power_kw = UNSET
        else:
            installed_power_kw = self.installed_power_kw

        installed_thrust_n: float | None | Unset
        if isinstance(self.installed_thrust_n, Unset):
            installed_thrust_n = UNSET
        else:
            installed_thrust_n = self.installed_thrust_n

        level1: dict[str, Any] | None | Unset
        if isinstance(self.level1, Unset):
            level1 = UNSET
        elif isinstance(self.level1, Level1Objective):
            level1 = self.level1.to_dict()
        else:
            level1 = self.level1

        level2_site: dict[str, Any] | None | Unset
        if isinstance(self.level2_site, Unset):
            level2_site = UNSET
        elif isinstance(self.level2_site, Level2SiteObjective):
            level2_site = self.level2_site.to_dict()
        else:
            level2_site = self.level2_site

        level3: dict[str, Any] | None | Unset
        if isinstance(self.level3, Unset):
            level3 = UNSET
        elif isinstance(self.level3, Level3Objective):
            level3 = self.level3.to_dict()
        else:
            level3 = self.level3

        operability: dict[str, Any] | None | Unset
        if isinstance(self.operability, Unset):
            operability = UNSET
        elif isinstance(self.operability, OperabilityObjective):
            operability = self.operability.to_dict()
        else:
            operability = self.operability


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "status": status,
            "values": values,
        })
        if installed_power_kw is not UNSET:
            field_dict["installed_power_kw"] = installed_power_kw
        if installed_thrust_n is not UNSET:
            field_dict["installed_thrust_n"] = installed_thrust_n
        if level1 is not UNSET:
            field_dict["level1"] = level1
        if level2_site is not UNSET:
            field_dict["level2_site"] = level2_site
        if level3 is not UNSET:
            field_dict["level3"] = level3
        if operability is not UNSET:
            field_dict["operability"] = operability

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.level_1_objective import Level1Objective # noqa: PLC0415
        from ..models.level_2_site_objective import Level2SiteObjective # noqa: PLC0415
        from ..models.level_3_objective import Level3Objective # noqa: PLC0415
        from ..models.operability_objective import OperabilityObjective # noqa: PLC0415
        from ..models.variant_values import VariantValues # noqa: PLC0415
        d = dict(src_dict)
        status = d.pop("status")

        values = VariantValues.from_dict(d.pop("values"))




        def _parse_installed_power_kw(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        installed_power_kw = _parse_installed_power_kw(d.pop("installed_power_kw", UNSET))


        def _parse_installed_thrust_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        installed_thrust_n = _parse_installed_thrust_n(d.pop("installed_thrust_n", UNSET))


        def _parse_level1(data: object) -> Level1Objective | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                level1_type_0 = Level1Objective.from_dict(data)



                return level1_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Level1Objective | None | Unset, data)

        level1 = _parse_level1(d.pop("level1", UNSET))


        def _parse_level2_site(data: object) -> Level2SiteObjective | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                level2_site_type_0 = Level2SiteObjective.from_dict(data)



                return level2_site_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Level2SiteObjective | None | Unset, data)

        level2_site = _parse_level2_site(d.pop("level2_site", UNSET))


        def _parse_level3(data: object) -> Level3Objective | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                level3_type_0 = Level3Objective.from_dict(data)



                return level3_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Level3Objective | None | Unset, data)

        level3 = _parse_level3(d.pop("level3", UNSET))


        def _parse_operability(data: object) -> None | OperabilityObjective | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                operability_type_0 = OperabilityObjective.from_dict(data)



                return operability_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OperabilityObjective | Unset, data)

        operability = _parse_operability(d.pop("operability", UNSET))


        variant = cls(
            status=status,
            values=values,
            installed_power_kw=installed_power_kw,
            installed_thrust_n=installed_thrust_n,
            level1=level1,
            level2_site=level2_site,
            level3=level3,
            operability=operability,
        )


        variant.additional_properties = d
        return variant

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
