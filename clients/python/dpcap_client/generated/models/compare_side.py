from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="CompareSide")



@_attrs_define
class CompareSide:
    """ One side of a comparison.

        Attributes:
            complete (bool):
            dynamic_limit_kn (list[float | None]):
            job (int):
            revision (int):
            static_limit_kn (list[float | None]):
            vessel (str):
     """

    complete: bool
    dynamic_limit_kn: list[float | None]
    job: int
    revision: int
    static_limit_kn: list[float | None]
    vessel: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        complete = self.complete

        dynamic_limit_kn = []
        for dynamic_limit_kn_item_data in self.dynamic_limit_kn:
            dynamic_limit_kn_item: float | None
            dynamic_limit_kn_item = dynamic_limit_kn_item_data
            dynamic_limit_kn.append(dynamic_limit_kn_item)



        job = self.job

        revision = self.revision

        static_limit_kn = []
        for static_limit_kn_item_data in self.static_limit_kn:
            static_limit_kn_item: float | None
            static_limit_kn_item = static_limit_kn_item_data
            static_limit_kn.append(static_limit_kn_item)



        vessel = self.vessel


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "complete": complete,
            "dynamic_limit_kn": dynamic_limit_kn,
            "job": job,
            "revision": revision,
            "static_limit_kn": static_limit_kn,
            "vessel": vessel,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        complete = d.pop("complete")

        dynamic_limit_kn = []
        _dynamic_limit_kn = d.pop("dynamic_limit_kn")
        for dynamic_limit_kn_item_data in (_dynamic_limit_kn):
            def _parse_dynamic_limit_kn_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            dynamic_limit_kn_item = _parse_dynamic_limit_kn_item(dynamic_limit_kn_item_data)

            dynamic_limit_kn.append(dynamic_limit_kn_item)


        job = d.pop("job")

        revision = d.pop("revision")

        static_limit_kn = []
        _static_limit_kn = d.pop("static_limit_kn")
        for static_limit_kn_item_data in (_static_limit_kn):
            def _parse_static_limit_kn_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            static_limit_kn_item = _parse_static_limit_kn_item(static_limit_kn_item_data)

            static_limit_kn.append(static_limit_kn_item)


        vessel = d.pop("vessel")

        compare_side = cls(
            complete=complete,
            dynamic_limit_kn=dynamic_limit_kn,
            job=job,
            revision=revision,
            static_limit_kn=static_limit_kn,
            vessel=vessel,
        )


        compare_side.additional_properties = d
        return compare_side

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
