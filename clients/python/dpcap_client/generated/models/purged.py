from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="Purged")



@_attrs_define
class Purged:
    """ What deleting a job removed.

        Attributes:
            cases (int):
            id (int): The job deleted.
            result_bytes (int): Bytes of summaries and series those results held.
            results (int): Results no other job referenced, deleted with it.
     """

    cases: int
    id: int
    result_bytes: int
    results: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        cases = self.cases

        id = self.id

        result_bytes = self.result_bytes

        results = self.results


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "cases": cases,
            "id": id,
            "result_bytes": result_bytes,
            "results": results,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cases = d.pop("cases")

        id = d.pop("id")

        result_bytes = d.pop("result_bytes")

        results = d.pop("results")

        purged = cls(
            cases=cases,
            id=id,
            result_bytes=result_bytes,
            results=results,
        )


        purged.additional_properties = d
        return purged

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
