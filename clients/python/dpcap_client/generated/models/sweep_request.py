from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.sweep_tag import SweepTag
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.failure_spec import FailureSpec
  from ..models.sweep_request_criteria_type_0 import SweepRequestCriteriaType0
  from ..models.sweep_request_directions_deg_type_1 import SweepRequestDirectionsDegType1
  from ..models.sweep_request_speeds_kn_type_1 import SweepRequestSpeedsKnType1





T = TypeVar("T", bound="SweepRequest")



@_attrs_define
class SweepRequest:
    """ A sweep: the grid (or, with `adaptive`, a search per direction) of station-keeping runs. A
    job holds at most 100,000 cases (speeds x directions x seeds; adaptive: directions).

        Attributes:
            directions_deg (list[float] | SweepRequestDirectionsDegType1): Directions the wind comes from, deg: a list or
                {from, to, step} with to >= from
            duration_s (float): Length of each run, s, in (0, 86400]; duration_s / dt_s at most 5 million steps.
            kind (SweepTag): The `kind` of a sweep request: `"sweep"`.
            vessel (str): A stored vessel's name.
            adaptive (float | None | Unset): Adaptive search resolution, kn, in (0, 10]: per direction a bisection seeded by
                the
                static limit instead of the grid.
            criteria (None | SweepRequestCriteriaType0 | Unset):
            dt_s (float | None | Unset): Integration step, s, in [0.0001, 0.2] (default 0.1 s).
            failure (FailureSpec | None | Unset):
            revision (int | None | Unset): The vessel's revision (default: the newest).
            seeds (int | None | Unset): Gust seeds per case, 1 to 100 (the worst counts).
            speeds_kn (list[float] | None | SweepRequestSpeedsKnType1 | Unset): Mean wind speeds, kn, each in (0, 200]: a
                list or {from, to, step} with to >= from
     """

    directions_deg: list[float] | SweepRequestDirectionsDegType1
    duration_s: float
    kind: SweepTag
    vessel: str
    adaptive: float | None | Unset = UNSET
    criteria: None | SweepRequestCriteriaType0 | Unset = UNSET
    dt_s: float | None | Unset = UNSET
    failure: FailureSpec | None | Unset = UNSET
    revision: int | None | Unset = UNSET
    seeds: int | None | Unset = UNSET
    speeds_kn: list[float] | None | SweepRequestSpeedsKnType1 | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.failure_spec import FailureSpec # noqa: PLC0415
        from ..models.sweep_request_criteria_type_0 import SweepRequestCriteriaType0 # noqa: PLC0415
        from ..models.sweep_request_directions_deg_type_1 import SweepRequestDirectionsDegType1 # noqa: PLC0415
        from ..models.sweep_request_speeds_kn_type_1 import SweepRequestSpeedsKnType1 # noqa: PLC0415
        directions_deg: dict[str, Any] | list[float]
        if isinstance(self.directions_deg, list):
            directions_deg = self.directions_deg


        else:
            directions_deg = self.directions_deg.to_dict()


        duration_s = self.duration_s

        kind = self.kind.value

        vessel = self.vessel

        adaptive: float | None | Unset
        if isinstance(self.adaptive, Unset):
            adaptive = UNSET
        else:
            adaptive = self.adaptive

        criteria: dict[str, Any] | None | Unset
        if isinstance(self.criteria, Unset):
            criteria = UNSET
        elif isinstance(self.criteria, SweepRequestCriteriaType0):
            criteria = self.criteria.to_dict()
        else:
            criteria = self.criteria

        dt_s: float | None | Unset
        if isinstance(self.dt_s, Unset):
            dt_s = UNSET
        else:
            dt_s = self.dt_s

        failure: dict[str, Any] | None | Unset
        if isinstance(self.failure, Unset):
            failure = UNSET
        elif isinstance(self.failure, FailureSpec):
            failure = self.failure.to_dict()
        else:
            failure = self.failure

        revision: int | None | Unset
        if isinstance(self.revision, Unset):
            revision = UNSET
        else:
            revision = self.revision

        seeds: int | None | Unset
        if isinstance(self.seeds, Unset):
            seeds = UNSET
        else:
            seeds = self.seeds

        speeds_kn: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.speeds_kn, Unset):
            speeds_kn = UNSET
        elif isinstance(self.speeds_kn, list):
            speeds_kn = self.speeds_kn


        elif isinstance(self.speeds_kn, SweepRequestSpeedsKnType1):
            speeds_kn = self.speeds_kn.to_dict()
        else:
            speeds_kn = self.speeds_kn


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "directions_deg": directions_deg,
            "duration_s": duration_s,
            "kind": kind,
            "vessel": vessel,
        })
        if adaptive is not UNSET:
            field_dict["adaptive"] = adaptive
        if criteria is not UNSET:
            field_dict["criteria"] = criteria
        if dt_s is not UNSET:
            field_dict["dt_s"] = dt_s
        if failure is not UNSET:
            field_dict["failure"] = failure
        if revision is not UNSET:
            field_dict["revision"] = revision
        if seeds is not UNSET:
            field_dict["seeds"] = seeds
        if speeds_kn is not UNSET:
            field_dict["speeds_kn"] = speeds_kn

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.failure_spec import FailureSpec # noqa: PLC0415
        from ..models.sweep_request_criteria_type_0 import SweepRequestCriteriaType0 # noqa: PLC0415
        from ..models.sweep_request_directions_deg_type_1 import SweepRequestDirectionsDegType1 # noqa: PLC0415
        from ..models.sweep_request_speeds_kn_type_1 import SweepRequestSpeedsKnType1 # noqa: PLC0415
        d = dict(src_dict)
        def _parse_directions_deg(data: object) -> list[float] | SweepRequestDirectionsDegType1:
            try:
                if not isinstance(data, list):
                    raise TypeError()
                directions_deg_type_0 = cast(list[float], data)

                return directions_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            directions_deg_type_1 = SweepRequestDirectionsDegType1.from_dict(data)



            return directions_deg_type_1

        directions_deg = _parse_directions_deg(d.pop("directions_deg"))


        duration_s = d.pop("duration_s")

        kind = SweepTag(d.pop("kind"))




        vessel = d.pop("vessel")

        def _parse_adaptive(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        adaptive = _parse_adaptive(d.pop("adaptive", UNSET))


        def _parse_criteria(data: object) -> None | SweepRequestCriteriaType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                criteria_type_0 = SweepRequestCriteriaType0.from_dict(data)



                return criteria_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SweepRequestCriteriaType0 | Unset, data)

        criteria = _parse_criteria(d.pop("criteria", UNSET))


        def _parse_dt_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        dt_s = _parse_dt_s(d.pop("dt_s", UNSET))


        def _parse_failure(data: object) -> FailureSpec | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                failure_type_0 = FailureSpec.from_dict(data)



                return failure_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FailureSpec | None | Unset, data)

        failure = _parse_failure(d.pop("failure", UNSET))


        def _parse_revision(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        revision = _parse_revision(d.pop("revision", UNSET))


        def _parse_seeds(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seeds = _parse_seeds(d.pop("seeds", UNSET))


        def _parse_speeds_kn(data: object) -> list[float] | None | SweepRequestSpeedsKnType1 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                speeds_kn_type_0 = cast(list[float], data)

                return speeds_kn_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                speeds_kn_type_1 = SweepRequestSpeedsKnType1.from_dict(data)



                return speeds_kn_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | SweepRequestSpeedsKnType1 | Unset, data)

        speeds_kn = _parse_speeds_kn(d.pop("speeds_kn", UNSET))


        sweep_request = cls(
            directions_deg=directions_deg,
            duration_s=duration_s,
            kind=kind,
            vessel=vessel,
            adaptive=adaptive,
            criteria=criteria,
            dt_s=dt_s,
            failure=failure,
            revision=revision,
            seeds=seeds,
            speeds_kn=speeds_kn,
        )

        return sweep_request

