from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.site_cell import SiteCell





T = TypeVar("T", bound="SiteDoc")



@_attrs_define
class SiteDoc:
    """ A built-in site.

        Attributes:
            cells (list[SiteCell]):
            name (str):
            probability_total (float):
            source (str): The citation, named in every answer over the site.
            title (str):
     """

    cells: list[SiteCell]
    name: str
    probability_total: float
    source: str
    title: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.site_cell import SiteCell # noqa: PLC0415
        cells = []
        for cells_item_data in self.cells:
            cells_item = cells_item_data.to_dict()
            cells.append(cells_item)



        name = self.name

        probability_total = self.probability_total

        source = self.source

        title = self.title


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "cells": cells,
            "name": name,
            "probability_total": probability_total,
            "source": source,
            "title": title,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.site_cell import SiteCell # noqa: PLC0415
        d = dict(src_dict)
        cells = []
        _cells = d.pop("cells")
        for cells_item_data in (_cells):
            cells_item = SiteCell.from_dict(cells_item_data)



            cells.append(cells_item)


        name = d.pop("name")

        probability_total = d.pop("probability_total")

        source = d.pop("source")

        title = d.pop("title")

        site_doc = cls(
            cells=cells,
            name=name,
            probability_total=probability_total,
            source=source,
            title=title,
        )


        site_doc.additional_properties = d
        return site_doc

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
