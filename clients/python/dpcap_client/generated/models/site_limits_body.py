from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.relation_row import RelationRow





T = TypeVar("T", bound="SiteLimitsBody")



@_attrs_define
class SiteLimitsBody:
    """ The body of a POST: the site's own relation (Table 2-1 without it).

        Attributes:
            relation (list[RelationRow] | None | Unset): At least two rows, at most 1000, the wind rising from row to row.
     """

    relation: list[RelationRow] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.relation_row import RelationRow # noqa: PLC0415
        relation: list[dict[str, Any]] | None | Unset
        if isinstance(self.relation, Unset):
            relation = UNSET
        elif isinstance(self.relation, list):
            relation = []
            for relation_type_0_item_data in self.relation:
                relation_type_0_item = relation_type_0_item_data.to_dict()
                relation.append(relation_type_0_item)


        else:
            relation = self.relation


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if relation is not UNSET:
            field_dict["relation"] = relation

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.relation_row import RelationRow # noqa: PLC0415
        d = dict(src_dict)
        def _parse_relation(data: object) -> list[RelationRow] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                relation_type_0 = []
                _relation_type_0 = data
                for relation_type_0_item_data in (_relation_type_0):
                    relation_type_0_item = RelationRow.from_dict(relation_type_0_item_data)



                    relation_type_0.append(relation_type_0_item)

                return relation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[RelationRow] | None | Unset, data)

        relation = _parse_relation(d.pop("relation", UNSET))


        site_limits_body = cls(
            relation=relation,
        )

        return site_limits_body

