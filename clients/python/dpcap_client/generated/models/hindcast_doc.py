from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.hindcast_summary import HindcastSummary
  from ..models.read_options import ReadOptions





T = TypeVar("T", bound="HindcastDoc")



@_attrs_define
class HindcastDoc:
    """ A stored hindcast: its id (for `"hindcast"` in an operability job), how it is read and what
    reading found.

        Attributes:
            bytes_ (int):
            created_at (str):
            id (str): SHA-256 (hex) of the bytes and the reading.
            name (str):
            reading (ReadOptions):
            summary (HindcastSummary): What reading a hindcast found: its steps, the skipped ones, its times and whom it
                credits.
     """

    bytes_: int
    created_at: str
    id: str
    name: str
    reading: ReadOptions
    summary: HindcastSummary
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.hindcast_summary import HindcastSummary # noqa: PLC0415
        from ..models.read_options import ReadOptions # noqa: PLC0415
        bytes_ = self.bytes_

        created_at = self.created_at

        id = self.id

        name = self.name

        reading = self.reading.to_dict()

        summary = self.summary.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "bytes": bytes_,
            "created_at": created_at,
            "id": id,
            "name": name,
            "reading": reading,
            "summary": summary,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.hindcast_summary import HindcastSummary # noqa: PLC0415
        from ..models.read_options import ReadOptions # noqa: PLC0415
        d = dict(src_dict)
        bytes_ = d.pop("bytes")

        created_at = d.pop("created_at")

        id = d.pop("id")

        name = d.pop("name")

        reading = ReadOptions.from_dict(d.pop("reading"))




        summary = HindcastSummary.from_dict(d.pop("summary"))




        hindcast_doc = cls(
            bytes_=bytes_,
            created_at=created_at,
            id=id,
            name=name,
            reading=reading,
            summary=summary,
        )


        hindcast_doc.additional_properties = d
        return hindcast_doc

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
