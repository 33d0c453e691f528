from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.edition import Edition
from typing import cast

if TYPE_CHECKING:
  from ..models.numbers import Numbers





T = TypeVar("T", bound="PolarLevel1")



@_attrs_define
class PolarLevel1:
    """ The intact vessel's DNV-ST-0111 Level 1 per direction of the sweep (edition 2021), beside the
    static and dynamic limits; the whole result is `GET /api/v1/vessels/{name}/level1` with
    `revision` and these `directions`.

        Attributes:
            content_hash (str): The Level 1 result's content hash (its `ETag` on the vessel's level1 endpoint).
            dp_number (list[int]): The intact DP number per direction of `directions_deg`.
            edition (Edition): Which text of DNV-ST-0111 a computation follows where the editions differ (cycloidal eta1,
                permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
            limit_wind_kn (list[float]): The same, kn.
            limit_wind_mps (list[float]): The intact limiting wind speed per direction, m/s.
            notation (str): DP capability-L1(A, B, C, D) over the sweep's directions (A: those within 330-30 deg).
            numbers (Numbers): A, B, C, D of the notation (C, D null when NA).
     """

    content_hash: str
    dp_number: list[int]
    edition: Edition
    limit_wind_kn: list[float]
    limit_wind_mps: list[float]
    notation: str
    numbers: Numbers
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.numbers import Numbers # noqa: PLC0415
        content_hash = self.content_hash

        dp_number = self.dp_number



        edition = self.edition.value

        limit_wind_kn = self.limit_wind_kn



        limit_wind_mps = self.limit_wind_mps



        notation = self.notation

        numbers = self.numbers.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "content_hash": content_hash,
            "dp_number": dp_number,
            "edition": edition,
            "limit_wind_kn": limit_wind_kn,
            "limit_wind_mps": limit_wind_mps,
            "notation": notation,
            "numbers": numbers,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.numbers import Numbers # noqa: PLC0415
        d = dict(src_dict)
        content_hash = d.pop("content_hash")

        dp_number = cast(list[int], d.pop("dp_number"))


        edition = Edition(d.pop("edition"))




        limit_wind_kn = cast(list[float], d.pop("limit_wind_kn"))


        limit_wind_mps = cast(list[float], d.pop("limit_wind_mps"))


        notation = d.pop("notation")

        numbers = Numbers.from_dict(d.pop("numbers"))




        polar_level_1 = cls(
            content_hash=content_hash,
            dp_number=dp_number,
            edition=edition,
            limit_wind_kn=limit_wind_kn,
            limit_wind_mps=limit_wind_mps,
            notation=notation,
            numbers=numbers,
        )


        polar_level_1.additional_properties = d
        return polar_level_1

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
