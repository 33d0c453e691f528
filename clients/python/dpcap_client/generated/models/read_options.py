from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.columns import Columns
  from ..models.file_conventions import FileConventions





T = TypeVar("T", bound="ReadOptions")



@_attrs_define
class ReadOptions:
    """ 
        Attributes:
            columns (Columns): Where each quantity is read from.
            conventions (FileConventions): How a file's wind, wave and current directions are written; every answer names
                them.
            skip_gaps (bool):
            constant_current (list[float] | None | Unset): A current (m/s, FROM deg) for every step where the file has none.
     """

    columns: Columns
    conventions: FileConventions
    skip_gaps: bool
    constant_current: list[float] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.columns import Columns # noqa: PLC0415
        from ..models.file_conventions import FileConventions # noqa: PLC0415
        columns = self.columns.to_dict()

        conventions = self.conventions.to_dict()

        skip_gaps = self.skip_gaps

        constant_current: list[float] | None | Unset
        if isinstance(self.constant_current, Unset):
            constant_current = UNSET
        elif isinstance(self.constant_current, list):
            constant_current = self.constant_current


        else:
            constant_current = self.constant_current


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "columns": columns,
            "conventions": conventions,
            "skip_gaps": skip_gaps,
        })
        if constant_current is not UNSET:
            field_dict["constant_current"] = constant_current

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.columns import Columns # noqa: PLC0415
        from ..models.file_conventions import FileConventions # noqa: PLC0415
        d = dict(src_dict)
        columns = Columns.from_dict(d.pop("columns"))




        conventions = FileConventions.from_dict(d.pop("conventions"))




        skip_gaps = d.pop("skip_gaps")

        def _parse_constant_current(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                constant_current_type_0 = cast(list[float], data)

                return constant_current_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        constant_current = _parse_constant_current(d.pop("constant_current", UNSET))


        read_options = cls(
            columns=columns,
            conventions=conventions,
            skip_gaps=skip_gaps,
            constant_current=constant_current,
        )


        read_options.additional_properties = d
        return read_options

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
