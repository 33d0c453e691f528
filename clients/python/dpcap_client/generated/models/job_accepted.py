from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_kind import JobKind
from ..models.job_status import JobStatus
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="JobAccepted")



@_attrs_define
class JobAccepted:
    """ A job as stored, with its cases reused from earlier results counted.

        Attributes:
            id (int):
            kind (JobKind): What a job runs.
            recomputed (int): Cases to compute.
            reused (int): Cases whose inputs matched a finished case: its result is reused.
            revision (int):
            status (JobStatus): Where a job is in its life.
            total (int): Cases (work items) in the job.
            vessel (str):
            rerun_of (int | None | Unset): The job this one reruns.
     """

    id: int
    kind: JobKind
    recomputed: int
    reused: int
    revision: int
    status: JobStatus
    total: int
    vessel: str
    rerun_of: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        id = self.id

        kind = self.kind.value

        recomputed = self.recomputed

        reused = self.reused

        revision = self.revision

        status = self.status.value

        total = self.total

        vessel = self.vessel

        rerun_of: int | None | Unset
        if isinstance(self.rerun_of, Unset):
            rerun_of = UNSET
        else:
            rerun_of = self.rerun_of


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "kind": kind,
            "recomputed": recomputed,
            "reused": reused,
            "revision": revision,
            "status": status,
            "total": total,
            "vessel": vessel,
        })
        if rerun_of is not UNSET:
            field_dict["rerun_of"] = rerun_of

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        id = d.pop("id")

        kind = JobKind(d.pop("kind"))




        recomputed = d.pop("recomputed")

        reused = d.pop("reused")

        revision = d.pop("revision")

        status = JobStatus(d.pop("status"))




        total = d.pop("total")

        vessel = d.pop("vessel")

        def _parse_rerun_of(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        rerun_of = _parse_rerun_of(d.pop("rerun_of", UNSET))


        job_accepted = cls(
            id=id,
            kind=kind,
            recomputed=recomputed,
            reused=reused,
            revision=revision,
            status=status,
            total=total,
            vessel=vessel,
            rerun_of=rerun_of,
        )


        job_accepted.additional_properties = d
        return job_accepted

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
