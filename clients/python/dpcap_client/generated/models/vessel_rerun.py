from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.job_accepted import JobAccepted
  from ..models.skipped import Skipped





T = TypeVar("T", bound="VesselRerun")



@_attrs_define
class VesselRerun:
    """ The reruns of a vessel's sweeps.

        Attributes:
            jobs (list[JobAccepted]):
            revision (int): The newest revision, which the reruns use.
            skipped (list[Skipped]):
            vessel (str):
     """

    jobs: list[JobAccepted]
    revision: int
    skipped: list[Skipped]
    vessel: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.job_accepted import JobAccepted # noqa: PLC0415
        from ..models.skipped import Skipped # noqa: PLC0415
        jobs = []
        for jobs_item_data in self.jobs:
            jobs_item = jobs_item_data.to_dict()
            jobs.append(jobs_item)



        revision = self.revision

        skipped = []
        for skipped_item_data in self.skipped:
            skipped_item = skipped_item_data.to_dict()
            skipped.append(skipped_item)



        vessel = self.vessel


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "jobs": jobs,
            "revision": revision,
            "skipped": skipped,
            "vessel": vessel,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.job_accepted import JobAccepted # noqa: PLC0415
        from ..models.skipped import Skipped # noqa: PLC0415
        d = dict(src_dict)
        jobs = []
        _jobs = d.pop("jobs")
        for jobs_item_data in (_jobs):
            jobs_item = JobAccepted.from_dict(jobs_item_data)



            jobs.append(jobs_item)


        revision = d.pop("revision")

        skipped = []
        _skipped = d.pop("skipped")
        for skipped_item_data in (_skipped):
            skipped_item = Skipped.from_dict(skipped_item_data)



            skipped.append(skipped_item)


        vessel = d.pop("vessel")

        vessel_rerun = cls(
            jobs=jobs,
            revision=revision,
            skipped=skipped,
            vessel=vessel,
        )


        vessel_rerun.additional_properties = d
        return vessel_rerun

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
