from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.method import Method
from typing import cast






T = TypeVar("T", bound="Refinement")



@_attrs_define
class Refinement:
    """ What the refinement of the grid's answer did.

        Attributes:
            evaluated (list[float]): The values evaluated beyond the grid, round after round.
            grid_below (float):
            grid_value (float): The grid's least meeting value and the grid value below it, before refinement.
            method (Method): How the bracket is narrowed.
            resolution (float): The widest bracket accepted, in the axis's unit.
     """

    evaluated: list[float]
    grid_below: float
    grid_value: float
    method: Method
    resolution: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        evaluated = self.evaluated



        grid_below = self.grid_below

        grid_value = self.grid_value

        method = self.method.value

        resolution = self.resolution


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "evaluated": evaluated,
            "grid_below": grid_below,
            "grid_value": grid_value,
            "method": method,
            "resolution": resolution,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        evaluated = cast(list[float], d.pop("evaluated"))


        grid_below = d.pop("grid_below")

        grid_value = d.pop("grid_value")

        method = Method(d.pop("method"))




        resolution = d.pop("resolution")

        refinement = cls(
            evaluated=evaluated,
            grid_below=grid_below,
            grid_value=grid_value,
            method=method,
            resolution=resolution,
        )


        refinement.additional_properties = d
        return refinement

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
