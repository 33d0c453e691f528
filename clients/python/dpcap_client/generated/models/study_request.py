from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.edition import Edition
from ..models.objective_name import ObjectiveName
from ..models.study_tag import StudyTag
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.link import Link
  from ..models.study_axis import StudyAxis
  from ..models.study_request_directions_deg_type_1 import StudyRequestDirectionsDegType1





T = TypeVar("T", bound="StudyRequest")



@_attrs_define
class StudyRequest:
    """ A design study, as `dpcap study`: variants of a stored vessel, its parameters varied by
    path, each variant's objective with its installed power and thrust. One work item per
    variant; `GET /api/v1/jobs/{id}/study` is the report. At most 100,000 variants.

        Attributes:
            axes (list[StudyAxis]): The parameters varied, at least one.
            kind (StudyTag): The `kind` of a study request: `"study"`.
            vessel (str): The base vessel: a stored vessel's name (it needs the Level 1 data only).
            design (None | str | Unset): `full` (every combination, the default), `sobol:N` (N space-filling points),
                `latin:N`
                (a Latin hypercube of N points) or
                `tornado` (each axis at its ends around the base design: the report's `tornado`). Example: full.
            details (bool | None | Unset): Keep each variant's intact per-direction state at the limit
                (`level1.intact.details`,
                default true: 97 % of a variant's result); false leaves it out, for thousands of variants.
            directions_deg (list[float] | None | StudyRequestDirectionsDegType1 | Unset): Directions of the Level 1
                analysis, deg, at most 360: a list or {from, to, step} with to >= from
            edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the editions differ (cycloidal
                eta1,
                permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
            links (list[Link] | Unset): Parameters that take an axis's value (AZ2's power with AZ1's).
            objective (ObjectiveName | Unset): What each variant is judged by (`level1` for now).
            resolution (float | None | Unset): With a target on a one-axis full study: narrow the least value's bracket to
                this width
                (the axis's unit) by further rounds of variants, bisection where the grid is monotone in
                the axis, its quarters where not (the report's `least.refinement`). The job's `total`
                grows with each round.
            revision (int | None | Unset): The vessel's revision (default: the newest).
            target (None | str | Unset): A notation to reach, read as "at least": `L1(8, 6, 5, 3)` (C, D may be NA). On a
                one-axis
                full study the report's `least` is the least value that meets it.
     """

    axes: list[StudyAxis]
    kind: StudyTag
    vessel: str
    design: None | str | Unset = UNSET
    details: bool | None | Unset = UNSET
    directions_deg: list[float] | None | StudyRequestDirectionsDegType1 | Unset = UNSET
    edition: Edition | Unset = UNSET
    links: list[Link] | Unset = UNSET
    objective: ObjectiveName | Unset = UNSET
    resolution: float | None | Unset = UNSET
    revision: int | None | Unset = UNSET
    target: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.link import Link # noqa: PLC0415
        from ..models.study_axis import StudyAxis # noqa: PLC0415
        from ..models.study_request_directions_deg_type_1 import StudyRequestDirectionsDegType1 # noqa: PLC0415
        axes = []
        for axes_item_data in self.axes:
            axes_item = axes_item_data.to_dict()
            axes.append(axes_item)



        kind = self.kind.value

        vessel = self.vessel

        design: None | str | Unset
        if isinstance(self.design, Unset):
            design = UNSET
        else:
            design = self.design

        details: bool | None | Unset
        if isinstance(self.details, Unset):
            details = UNSET
        else:
            details = self.details

        directions_deg: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.directions_deg, Unset):
            directions_deg = UNSET
        elif isinstance(self.directions_deg, list):
            directions_deg = self.directions_deg


        elif isinstance(self.directions_deg, StudyRequestDirectionsDegType1):
            directions_deg = self.directions_deg.to_dict()
        else:
            directions_deg = self.directions_deg

        edition: str | Unset = UNSET
        if not isinstance(self.edition, Unset):
            edition = self.edition.value


        links: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.links, Unset):
            links = []
            for links_item_data in self.links:
                links_item = links_item_data.to_dict()
                links.append(links_item)



        objective: str | Unset = UNSET
        if not isinstance(self.objective, Unset):
            objective = self.objective.value


        resolution: float | None | Unset
        if isinstance(self.resolution, Unset):
            resolution = UNSET
        else:
            resolution = self.resolution

        revision: int | None | Unset
        if isinstance(self.revision, Unset):
            revision = UNSET
        else:
            revision = self.revision

        target: None | str | Unset
        if isinstance(self.target, Unset):
            target = UNSET
        else:
            target = self.target


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "axes": axes,
            "kind": kind,
            "vessel": vessel,
        })
        if design is not UNSET:
            field_dict["design"] = design
        if details is not UNSET:
            field_dict["details"] = details
        if directions_deg is not UNSET:
            field_dict["directions_deg"] = directions_deg
        if edition is not UNSET:
            field_dict["edition"] = edition
        if links is not UNSET:
            field_dict["links"] = links
        if objective is not UNSET:
            field_dict["objective"] = objective
        if resolution is not UNSET:
            field_dict["resolution"] = resolution
        if revision is not UNSET:
            field_dict["revision"] = revision
        if target is not UNSET:
            field_dict["target"] = target

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.link import Link # noqa: PLC0415
        from ..models.study_axis import StudyAxis # noqa: PLC0415
        from ..models.study_request_directions_deg_type_1 import StudyRequestDirectionsDegType1 # noqa: PLC0415
        d = dict(src_dict)
        axes = []
        _axes = d.pop("axes")
        for axes_item_data in (_axes):
            axes_item = StudyAxis.from_dict(axes_item_data)



            axes.append(axes_item)


        kind = StudyTag(d.pop("kind"))




        vessel = d.pop("vessel")

        def _parse_design(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        design = _parse_design(d.pop("design", UNSET))


        def _parse_details(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        details = _parse_details(d.pop("details", UNSET))


        def _parse_directions_deg(data: object) -> list[float] | None | StudyRequestDirectionsDegType1 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                directions_deg_type_0 = cast(list[float], data)

                return directions_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                directions_deg_type_1 = StudyRequestDirectionsDegType1.from_dict(data)



                return directions_deg_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | StudyRequestDirectionsDegType1 | Unset, data)

        directions_deg = _parse_directions_deg(d.pop("directions_deg", UNSET))


        _edition = d.pop("edition", UNSET)
        edition: Edition | Unset
        if isinstance(_edition,  Unset):
            edition = UNSET
        else:
            edition = Edition(_edition)




        _links = d.pop("links", UNSET)
        links: list[Link] | Unset = UNSET
        if _links is not UNSET:
            links = []
            for links_item_data in _links:
                links_item = Link.from_dict(links_item_data)



                links.append(links_item)


        _objective = d.pop("objective", UNSET)
        objective: ObjectiveName | Unset
        if isinstance(_objective,  Unset):
            objective = UNSET
        else:
            objective = ObjectiveName(_objective)




        def _parse_resolution(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        resolution = _parse_resolution(d.pop("resolution", UNSET))


        def _parse_revision(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        revision = _parse_revision(d.pop("revision", UNSET))


        def _parse_target(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        target = _parse_target(d.pop("target", UNSET))


        study_request = cls(
            axes=axes,
            kind=kind,
            vessel=vessel,
            design=design,
            details=details,
            directions_deg=directions_deg,
            edition=edition,
            links=links,
            objective=objective,
            resolution=resolution,
            revision=revision,
            target=target,
        )

        return study_request

