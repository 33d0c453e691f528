from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="RelationRow")



@_attrs_define
class RelationRow:
    """ One row of a site's relation (full scale), as `dpcap site --relation FILE` reads them.

        Attributes:
            current_mps (float): Current speed, m/s.
            hs_m (float): Significant wave height, m.
            tp_s (float): Peak period, s; above 0 where `hs_m` is.
            wind_mps (float): Mean wind speed at 10 m, m/s; rising from row to row.
     """

    current_mps: float
    hs_m: float
    tp_s: float
    wind_mps: float





    def to_dict(self) -> dict[str, Any]:
        current_mps = self.current_mps

        hs_m = self.hs_m

        tp_s = self.tp_s

        wind_mps = self.wind_mps


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "current_mps": current_mps,
            "hs_m": hs_m,
            "tp_s": tp_s,
            "wind_mps": wind_mps,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        current_mps = d.pop("current_mps")

        hs_m = d.pop("hs_m")

        tp_s = d.pop("tp_s")

        wind_mps = d.pop("wind_mps")

        relation_row = cls(
            current_mps=current_mps,
            hs_m=hs_m,
            tp_s=tp_s,
            wind_mps=wind_mps,
        )

        return relation_row

