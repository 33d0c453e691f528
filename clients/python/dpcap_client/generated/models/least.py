from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.refinement import Refinement





T = TypeVar("T", bound="Least")



@_attrs_define
class Least:
    """ The least value of a one-axis study that meets the target, with the value below it that does
    not. No monotonicity is assumed: a value above that fails again is reported too, so a caller
    sees where more is not better.

        Attributes:
            failing_above (list[float]): Values above the found one that fail again (the objective is not monotone there).
            below (float | None | Unset): The greatest value below it evaluated that does not meet it (null where the axis's
                least value meets it).
            reason (None | str | Unset):
            refinement (None | Refinement | Unset):
            value (float | None | Unset):
            variant (int | None | Unset): The variant found (its index in the study's `variants`, the refinement's after the
                grid's), null where none meets the target.
     """

    failing_above: list[float]
    below: float | None | Unset = UNSET
    reason: None | str | Unset = UNSET
    refinement: None | Refinement | Unset = UNSET
    value: float | None | Unset = UNSET
    variant: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.refinement import Refinement # noqa: PLC0415
        failing_above = self.failing_above



        below: float | None | Unset
        if isinstance(self.below, Unset):
            below = UNSET
        else:
            below = self.below

        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
        else:
            reason = self.reason

        refinement: dict[str, Any] | None | Unset
        if isinstance(self.refinement, Unset):
            refinement = UNSET
        elif isinstance(self.refinement, Refinement):
            refinement = self.refinement.to_dict()
        else:
            refinement = self.refinement

        value: float | None | Unset
        if isinstance(self.value, Unset):
            value = UNSET
        else:
            value = self.value

        variant: int | None | Unset
        if isinstance(self.variant, Unset):
            variant = UNSET
        else:
            variant = self.variant


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "failing_above": failing_above,
        })
        if below is not UNSET:
            field_dict["below"] = below
        if reason is not UNSET:
            field_dict["reason"] = reason
        if refinement is not UNSET:
            field_dict["refinement"] = refinement
        if value is not UNSET:
            field_dict["value"] = value
        if variant is not UNSET:
            field_dict["variant"] = variant

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.refinement import Refinement # noqa: PLC0415
        d = dict(src_dict)
        failing_above = cast(list[float], d.pop("failing_above"))


        def _parse_below(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        below = _parse_below(d.pop("below", UNSET))


        def _parse_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        reason = _parse_reason(d.pop("reason", UNSET))


        def _parse_refinement(data: object) -> None | Refinement | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                refinement_type_0 = Refinement.from_dict(data)



                return refinement_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Refinement | Unset, data)

        refinement = _parse_refinement(d.pop("refinement", UNSET))


        def _parse_value(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        value = _parse_value(d.pop("value", UNSET))


        def _parse_variant(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        variant = _parse_variant(d.pop("variant", UNSET))


        least = cls(
            failing_above=failing_above,
            below=below,
            reason=reason,
            refinement=refinement,
            value=value,
            variant=variant,
        )


        least.additional_properties = d
        return least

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
