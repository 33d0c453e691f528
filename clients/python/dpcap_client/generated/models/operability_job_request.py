from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.operability_tag import OperabilityTag
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.operability_job_options import OperabilityJobOptions





T = TypeVar("T", bound="OperabilityJobRequest")



@_attrs_define
class OperabilityJobRequest:
    """ Operability at a site, as `dpcap operability`: per heading (fixed, and the best each hour)
    and condition the share of a hindcast's hours, or of a built-in site's probability, the
    vessel keeps position. The work items are chunks of hours (or the site's cells) of one
    condition (every heading); `GET /api/v1/jobs/{id}/operability` is the answer.

        Attributes:
            kind (OperabilityTag): The `kind` of an operability request: `"operability"`.
            vessel (str): A stored vessel's name; it needs the Level 1 data only.
            hindcast (None | str | Unset): A stored hindcast's id (`POST /api/v1/hindcasts`); or `site`.
            options (OperabilityJobOptions | Unset): The question's options (every one has a default).
            revision (int | None | Unset): The vessel's revision (default: the newest).
            site (None | str | Unset): A built-in site's name (`north-atlantic`, `north-pacific`: Bales 1983's open-ocean
                annual sea states, a scatter without directions); or `hindcast`.
     """

    kind: OperabilityTag
    vessel: str
    hindcast: None | str | Unset = UNSET
    options: OperabilityJobOptions | Unset = UNSET
    revision: int | None | Unset = UNSET
    site: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.operability_job_options import OperabilityJobOptions # noqa: PLC0415
        kind = self.kind.value

        vessel = self.vessel

        hindcast: None | str | Unset
        if isinstance(self.hindcast, Unset):
            hindcast = UNSET
        else:
            hindcast = self.hindcast

        options: dict[str, Any] | Unset = UNSET
        if not isinstance(self.options, Unset):
            options = self.options.to_dict()

        revision: int | None | Unset
        if isinstance(self.revision, Unset):
            revision = UNSET
        else:
            revision = self.revision

        site: None | str | Unset
        if isinstance(self.site, Unset):
            site = UNSET
        else:
            site = self.site


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "kind": kind,
            "vessel": vessel,
        })
        if hindcast is not UNSET:
            field_dict["hindcast"] = hindcast
        if options is not UNSET:
            field_dict["options"] = options
        if revision is not UNSET:
            field_dict["revision"] = revision
        if site is not UNSET:
            field_dict["site"] = site

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.operability_job_options import OperabilityJobOptions # noqa: PLC0415
        d = dict(src_dict)
        kind = OperabilityTag(d.pop("kind"))




        vessel = d.pop("vessel")

        def _parse_hindcast(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        hindcast = _parse_hindcast(d.pop("hindcast", UNSET))


        _options = d.pop("options", UNSET)
        options: OperabilityJobOptions | Unset
        if isinstance(_options,  Unset):
            options = UNSET
        else:
            options = OperabilityJobOptions.from_dict(_options)




        def _parse_revision(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        revision = _parse_revision(d.pop("revision", UNSET))


        def _parse_site(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        site = _parse_site(d.pop("site", UNSET))


        operability_job_request = cls(
            kind=kind,
            vessel=vessel,
            hindcast=hindcast,
            options=options,
            revision=revision,
            site=site,
        )

        return operability_job_request

