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

if TYPE_CHECKING:
  from ..models.job_doc_request import JobDocRequest
  from ..models.job_doc_summary_type_0 import JobDocSummaryType0
  from ..models.progress import Progress





T = TypeVar("T", bound="JobDoc")



@_attrs_define
class JobDoc:
    """ A job: its request, status, progress and timings (UTC, ISO 8601).

        Attributes:
            created_at (str):
            id (int):
            kind (JobKind): What a job runs.
            progress (Progress):
            request (JobDocRequest): The request as stored (pinned to its revision).
            reused (int):
            revision (int):
            status (JobStatus): Where a job is in its life.
            vessel (str):
            error (None | str | Unset): Why the job failed.
            finished_at (None | str | Unset):
            rerun_of (int | None | Unset):
            started_at (None | str | Unset):
            summary (JobDocSummaryType0 | None | Unset): A finished scenario's summary.
     """

    created_at: str
    id: int
    kind: JobKind
    progress: Progress
    request: JobDocRequest
    reused: int
    revision: int
    status: JobStatus
    vessel: str
    error: None | str | Unset = UNSET
    finished_at: None | str | Unset = UNSET
    rerun_of: int | None | Unset = UNSET
    started_at: None | str | Unset = UNSET
    summary: JobDocSummaryType0 | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.job_doc_request import JobDocRequest # noqa: PLC0415
        from ..models.job_doc_summary_type_0 import JobDocSummaryType0 # noqa: PLC0415
        from ..models.progress import Progress # noqa: PLC0415
        created_at = self.created_at

        id = self.id

        kind = self.kind.value

        progress = self.progress.to_dict()

        request = self.request.to_dict()

        reused = self.reused

        revision = self.revision

        status = self.status.value

        vessel = self.vessel

        error: None | str | Unset
        if isinstance(self.error, Unset):
            error = UNSET
        else:
            error = self.error

        finished_at: None | str | Unset
        if isinstance(self.finished_at, Unset):
            finished_at = UNSET
        else:
            finished_at = self.finished_at

        rerun_of: int | None | Unset
        if isinstance(self.rerun_of, Unset):
            rerun_of = UNSET
        else:
            rerun_of = self.rerun_of

        started_at: None | str | Unset
        if isinstance(self.started_at, Unset):
            started_at = UNSET
        else:
            started_at = self.started_at

        summary: dict[str, Any] | None | Unset
        if isinstance(self.summary, Unset):
            summary = UNSET
        elif isinstance(self.summary, JobDocSummaryType0):
            summary = self.summary.to_dict()
        else:
            summary = self.summary


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "created_at": created_at,
            "id": id,
            "kind": kind,
            "progress": progress,
            "request": request,
            "reused": reused,
            "revision": revision,
            "status": status,
            "vessel": vessel,
        })
        if error is not UNSET:
            field_dict["error"] = error
        if finished_at is not UNSET:
            field_dict["finished_at"] = finished_at
        if rerun_of is not UNSET:
            field_dict["rerun_of"] = rerun_of
        if started_at is not UNSET:
            field_dict["started_at"] = started_at
        if summary is not UNSET:
            field_dict["summary"] = summary

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.job_doc_request import JobDocRequest # noqa: PLC0415
        from ..models.job_doc_summary_type_0 import JobDocSummaryType0 # noqa: PLC0415
        from ..models.progress import Progress # noqa: PLC0415
        d = dict(src_dict)
        created_at = d.pop("created_at")

        id = d.pop("id")

        kind = JobKind(d.pop("kind"))




        progress = Progress.from_dict(d.pop("progress"))




        request = JobDocRequest.from_dict(d.pop("request"))




        reused = d.pop("reused")

        revision = d.pop("revision")

        status = JobStatus(d.pop("status"))




        vessel = d.pop("vessel")

        def _parse_error(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        error = _parse_error(d.pop("error", UNSET))


        def _parse_finished_at(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        finished_at = _parse_finished_at(d.pop("finished_at", UNSET))


        def _parse_rerun_of(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        rerun_of = _parse_rerun_of(d.pop("rerun_of", UNSET))


        def _parse_started_at(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        started_at = _parse_started_at(d.pop("started_at", UNSET))


        def _parse_summary(data: object) -> JobDocSummaryType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                summary_type_0 = JobDocSummaryType0.from_dict(data)



                return summary_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JobDocSummaryType0 | None | Unset, data)

        summary = _parse_summary(d.pop("summary", UNSET))


        job_doc = cls(
            created_at=created_at,
            id=id,
            kind=kind,
            progress=progress,
            request=request,
            reused=reused,
            revision=revision,
            status=status,
            vessel=vessel,
            error=error,
            finished_at=finished_at,
            rerun_of=rerun_of,
            started_at=started_at,
            summary=summary,
        )


        job_doc.additional_properties = d
        return job_doc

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
