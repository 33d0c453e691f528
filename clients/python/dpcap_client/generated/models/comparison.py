from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.compare_side import CompareSide





T = TypeVar("T", bound="Comparison")



@_attrs_define
class Comparison:
    """ Two sweeps' polars over the same directions and b minus a per direction.

        Attributes:
            a (CompareSide): One side of a comparison.
            b (CompareSide): One side of a comparison.
            directions_deg (list[float]):
            dynamic_difference_kn (list[float | None]):
            static_difference_kn (list[float | None]):
     """

    a: CompareSide
    b: CompareSide
    directions_deg: list[float]
    dynamic_difference_kn: list[float | None]
    static_difference_kn: list[float | None]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.compare_side import CompareSide # noqa: PLC0415
        a = self.a.to_dict()

        b = self.b.to_dict()

        directions_deg = self.directions_deg



        dynamic_difference_kn = []
        for dynamic_difference_kn_item_data in self.dynamic_difference_kn:
            dynamic_difference_kn_item: float | None
            dynamic_difference_kn_item = dynamic_difference_kn_item_data
            dynamic_difference_kn.append(dynamic_difference_kn_item)



        static_difference_kn = []
        for static_difference_kn_item_data in self.static_difference_kn:
            static_difference_kn_item: float | None
            static_difference_kn_item = static_difference_kn_item_data
            static_difference_kn.append(static_difference_kn_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "a": a,
            "b": b,
            "directions_deg": directions_deg,
            "dynamic_difference_kn": dynamic_difference_kn,
            "static_difference_kn": static_difference_kn,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.compare_side import CompareSide # noqa: PLC0415
        d = dict(src_dict)
        a = CompareSide.from_dict(d.pop("a"))




        b = CompareSide.from_dict(d.pop("b"))




        directions_deg = cast(list[float], d.pop("directions_deg"))


        dynamic_difference_kn = []
        _dynamic_difference_kn = d.pop("dynamic_difference_kn")
        for dynamic_difference_kn_item_data in (_dynamic_difference_kn):
            def _parse_dynamic_difference_kn_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            dynamic_difference_kn_item = _parse_dynamic_difference_kn_item(dynamic_difference_kn_item_data)

            dynamic_difference_kn.append(dynamic_difference_kn_item)


        static_difference_kn = []
        _static_difference_kn = d.pop("static_difference_kn")
        for static_difference_kn_item_data in (_static_difference_kn):
            def _parse_static_difference_kn_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            static_difference_kn_item = _parse_static_difference_kn_item(static_difference_kn_item_data)

            static_difference_kn.append(static_difference_kn_item)


        comparison = cls(
            a=a,
            b=b,
            directions_deg=directions_deg,
            dynamic_difference_kn=dynamic_difference_kn,
            static_difference_kn=static_difference_kn,
        )


        comparison.additional_properties = d
        return comparison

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
