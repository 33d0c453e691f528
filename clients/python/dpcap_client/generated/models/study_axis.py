from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.study_axis_values_type_1 import StudyAxisValuesType1





T = TypeVar("T", bound="StudyAxis")



@_attrs_define
class StudyAxis:
    """ One axis of a study: a parameter's path and its values.

        Attributes:
            path (str): A number of the vessel's document by path (`GET /api/v1/vessels/{name}/parameters`
                lists them): `thrusters.BT1.power_kw`, `wind.lateral_area`, ...
            values (list[float] | StudyAxisValuesType1): The axis's values: a list or {from, to, step} with to >= from (a
                value the vessel cannot take fails that variant)
     """

    path: str
    values: list[float] | StudyAxisValuesType1





    def to_dict(self) -> dict[str, Any]:
        from ..models.study_axis_values_type_1 import StudyAxisValuesType1 # noqa: PLC0415
        path = self.path

        values: dict[str, Any] | list[float]
        if isinstance(self.values, list):
            values = self.values


        else:
            values = self.values.to_dict()



        field_dict: dict[str, Any] = {}

        field_dict.update({
            "path": path,
            "values": values,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.study_axis_values_type_1 import StudyAxisValuesType1 # noqa: PLC0415
        d = dict(src_dict)
        path = d.pop("path")

        def _parse_values(data: object) -> list[float] | StudyAxisValuesType1:
            try:
                if not isinstance(data, list):
                    raise TypeError()
                values_type_0 = cast(list[float], data)

                return values_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            values_type_1 = StudyAxisValuesType1.from_dict(data)



            return values_type_1

        values = _parse_values(d.pop("values"))


        study_axis = cls(
            path=path,
            values=values,
        )

        return study_axis

