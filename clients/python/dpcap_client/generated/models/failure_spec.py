from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="FailureSpec")



@_attrs_define
class FailureSpec:
    """ At `at_s` the redundancy group `group` (a name in the vessel's `power.redundancy_groups`)
    is lost: its thrusters' drives trip and spin down, and the allocator re-plans with the rest.

        Attributes:
            at_s (float):
            group (str):
     """

    at_s: float
    group: str





    def to_dict(self) -> dict[str, Any]:
        at_s = self.at_s

        group = self.group


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "at_s": at_s,
            "group": group,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        at_s = d.pop("at_s")

        group = d.pop("group")

        failure_spec = cls(
            at_s=at_s,
            group=group,
        )

        return failure_spec

