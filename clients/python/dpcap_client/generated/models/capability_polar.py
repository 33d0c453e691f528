from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.adaptive_summary import AdaptiveSummary





T = TypeVar("T", bound="CapabilityPolar")



@_attrs_define
class CapabilityPolar:
    """ The static and the dynamic capability polar side by side: the one polar document of
    `dpcap sweep --format json` and of a sweep job's polar.

        Attributes:
            directions_deg (list[float]):
            dynamic_limit_kn (list[float | None]): Per direction the dynamic limit wind speed, kn (`None`: even the lowest
                speed fails, or
                not known yet).
            static_limit_kn (list[float | None]): Per direction the static limit wind speed, kn (`None`: no limit).
            adaptive (list[AdaptiveSummary] | None | Unset): Adaptive sweeps: each direction's search.
     """

    directions_deg: list[float]
    dynamic_limit_kn: list[float | None]
    static_limit_kn: list[float | None]
    adaptive: list[AdaptiveSummary] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.adaptive_summary import AdaptiveSummary # noqa: PLC0415
        directions_deg = self.directions_deg



        dynamic_limit_kn = []
        for dynamic_limit_kn_item_data in self.dynamic_limit_kn:
            dynamic_limit_kn_item: float | None
            dynamic_limit_kn_item = dynamic_limit_kn_item_data
            dynamic_limit_kn.append(dynamic_limit_kn_item)



        static_limit_kn = []
        for static_limit_kn_item_data in self.static_limit_kn:
            static_limit_kn_item: float | None
            static_limit_kn_item = static_limit_kn_item_data
            static_limit_kn.append(static_limit_kn_item)



        adaptive: list[dict[str, Any]] | None | Unset
        if isinstance(self.adaptive, Unset):
            adaptive = UNSET
        elif isinstance(self.adaptive, list):
            adaptive = []
            for adaptive_type_0_item_data in self.adaptive:
                adaptive_type_0_item = adaptive_type_0_item_data.to_dict()
                adaptive.append(adaptive_type_0_item)


        else:
            adaptive = self.adaptive


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "directions_deg": directions_deg,
            "dynamic_limit_kn": dynamic_limit_kn,
            "static_limit_kn": static_limit_kn,
        })
        if adaptive is not UNSET:
            field_dict["adaptive"] = adaptive

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.adaptive_summary import AdaptiveSummary # noqa: PLC0415
        d = dict(src_dict)
        directions_deg = cast(list[float], d.pop("directions_deg"))


        dynamic_limit_kn = []
        _dynamic_limit_kn = d.pop("dynamic_limit_kn")
        for dynamic_limit_kn_item_data in (_dynamic_limit_kn):
            def _parse_dynamic_limit_kn_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            dynamic_limit_kn_item = _parse_dynamic_limit_kn_item(dynamic_limit_kn_item_data)

            dynamic_limit_kn.append(dynamic_limit_kn_item)


        static_limit_kn = []
        _static_limit_kn = d.pop("static_limit_kn")
        for static_limit_kn_item_data in (_static_limit_kn):
            def _parse_static_limit_kn_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            static_limit_kn_item = _parse_static_limit_kn_item(static_limit_kn_item_data)

            static_limit_kn.append(static_limit_kn_item)


        def _parse_adaptive(data: object) -> list[AdaptiveSummary] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                adaptive_type_0 = []
                _adaptive_type_0 = data
                for adaptive_type_0_item_data in (_adaptive_type_0):
                    adaptive_type_0_item = AdaptiveSummary.from_dict(adaptive_type_0_item_data)



                    adaptive_type_0.append(adaptive_type_0_item)

                return adaptive_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[AdaptiveSummary] | None | Unset, data)

        adaptive = _parse_adaptive(d.pop("adaptive", UNSET))


        capability_polar = cls(
            directions_deg=directions_deg,
            dynamic_limit_kn=dynamic_limit_kn,
            static_limit_kn=static_limit_kn,
            adaptive=adaptive,
        )


        capability_polar.additional_properties = d
        return capability_polar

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
