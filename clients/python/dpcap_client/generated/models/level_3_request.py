from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.level_3_tag import Level3Tag
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.level_3_options import Level3Options





T = TypeVar("T", bound="Level3Request")



@_attrs_define
class Level3Request:
    """ A DNV-ST-0111 Level 3 study, as `dpcap level3`: per direction and condition (intact, and with
    `options.failures` each redundancy group lost) the highest DP number whose runs hold the
    position within 5 m and the heading within 3 deg, the worst of the seeds. One work item per
    direction and condition, searched on a worker. `GET /api/v1/jobs/{id}/level3` is the report.

        Attributes:
            kind (Level3Tag): The `kind` of a Level 3 request: `"level3"`.
            vessel (str): A stored vessel's name; it must be simulatable.
            options (Level3Options | Unset): How a Level 3 study runs.
            revision (int | None | Unset): The vessel's revision (default: the newest).
     """

    kind: Level3Tag
    vessel: str
    options: Level3Options | Unset = UNSET
    revision: int | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.level_3_options import Level3Options # noqa: PLC0415
        kind = self.kind.value

        vessel = self.vessel

        options: dict[str, Any] | Unset = UNSET
        if not isinstance(self.options, Unset):
            options = self.options.to_dict()

        revision: int | None | Unset
        if isinstance(self.revision, Unset):
            revision = UNSET
        else:
            revision = self.revision


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "kind": kind,
            "vessel": vessel,
        })
        if options is not UNSET:
            field_dict["options"] = options
        if revision is not UNSET:
            field_dict["revision"] = revision

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.level_3_options import Level3Options # noqa: PLC0415
        d = dict(src_dict)
        kind = Level3Tag(d.pop("kind"))




        vessel = d.pop("vessel")

        _options = d.pop("options", UNSET)
        options: Level3Options | Unset
        if isinstance(_options,  Unset):
            options = UNSET
        else:
            options = Level3Options.from_dict(_options)




        def _parse_revision(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        revision = _parse_revision(d.pop("revision", UNSET))


        level_3_request = cls(
            kind=kind,
            vessel=vessel,
            options=options,
            revision=revision,
        )

        return level_3_request

