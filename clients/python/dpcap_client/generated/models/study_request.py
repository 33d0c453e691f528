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
  from ..models.external_force import ExternalForce
  from ..models.level_3_options import Level3Options
  from ..models.link import Link
  from ..models.relation_row import RelationRow
  from ..models.study_axis import StudyAxis
  from ..models.study_request_directions_deg_type_1 import StudyRequestDirectionsDegType1
  from ..models.study_request_headings_deg_type_1 import StudyRequestHeadingsDegType1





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
            current_offset_deg (float | None | Unset): Level 2-Site: where the current comes from relative to the wind, deg
                clockwise
                (default 0).
            design (None | str | Unset): `full` (every combination, the default), `sobol:N` (N space-filling points),
                `latin:N`
                (a Latin hypercube of N points) or
                `tornado` (each axis at its ends around the base design: the report's `tornado`). Example: full.
            details (bool | None | Unset): Keep each variant's intact per-direction state at the limit
                (`level1.intact.details`,
                default true: 97 % of a variant's result); false leaves it out, for thousands of variants.
            directions_deg (list[float] | None | StudyRequestDirectionsDegType1 | Unset): Directions of the Level 1
                analysis, deg, at most 360: a list or {from, to, step} with to >= from
            dynamic_factor (float | None | Unset): The factor on the environmental loads, in (0, 10] (default 1.25).
            edition (Edition | Unset): Which text of DNV-ST-0111 a computation follows where the editions differ (cycloidal
                eta1,
                permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
            external (ExternalForce | None | Unset):
            failures (bool | None | Unset): Operability and Level 2-Site: every redundancy group's loss and the worst case
                too
                (default false); a target then reads the worst case.
            headings_deg (list[float] | None | StudyRequestHeadingsDegType1 | Unset): The vessel's headings, deg clockwise
                from north, at most 720: a list or {from, to, step} with to >= from
            hindcast (None | str | Unset): Operability: a stored hindcast's id (`POST /api/v1/hindcasts`); or `site`.
            level3 (Level3Options | None | Unset):
            links (list[Link] | Unset): Parameters that take an axis's value (AZ2's power with AZ1's).
            objective (ObjectiveName | Unset): What each variant is judged by: `level1`, `operability`, `level2-site` or
                `level3`.
            relation (list[RelationRow] | None | Unset): Level 2-Site: the site's relation of wind to sea and current, 2 to
                1000 rows of rising
                wind (default Table 2-1 at full scale).
            resolution (float | None | Unset): With a target on a one-axis full study: narrow the least value's bracket to
                this width
                (the axis's unit) by further rounds of variants, bisection where the grid is monotone in
                the axis, its quarters where not (the report's `least.refinement`). The job's `total`
                grows with each round.
            revision (int | None | Unset): The vessel's revision (default: the newest).
            site (None | str | Unset): Operability: a built-in site's name (`north-atlantic`, `north-pacific`); or
                `hindcast`.
            target (None | str | Unset): What to reach, read as "at least": a notation `L1(8, 6, 5, 3)` (C, D may be NA;
                level1), a
                best-heading workable share `90%` or `0.9` (operability) or a least limiting wind over
                the directions `15 m/s` (level2-site); the worst case's where `failures` is asked (Level
                1: always), else intact's. On a one-axis full study the report's `least` is the least
                value that meets it.
            utilisation_limit (float | None | Unset): Operability: workable where the utilisation is at most this, in (0,
                10] (default 1).
            waves_offset_deg (float | None | Unset): Level 2-Site: where the waves come from relative to the wind, deg
                clockwise (default 0).
     """

    axes: list[StudyAxis]
    kind: StudyTag
    vessel: str
    current_offset_deg: float | None | Unset = UNSET
    design: None | str | Unset = UNSET
    details: bool | None | Unset = UNSET
    directions_deg: list[float] | None | StudyRequestDirectionsDegType1 | Unset = UNSET
    dynamic_factor: float | None | Unset = UNSET
    edition: Edition | Unset = UNSET
    external: ExternalForce | None | Unset = UNSET
    failures: bool | None | Unset = UNSET
    headings_deg: list[float] | None | StudyRequestHeadingsDegType1 | Unset = UNSET
    hindcast: None | str | Unset = UNSET
    level3: Level3Options | None | Unset = UNSET
    links: list[Link] | Unset = UNSET
    objective: ObjectiveName | Unset = UNSET
    relation: list[RelationRow] | None | Unset = UNSET
    resolution: float | None | Unset = UNSET
    revision: int | None | Unset = UNSET
    site: None | str | Unset = UNSET
    target: None | str | Unset = UNSET
    utilisation_limit: float | None | Unset = UNSET
    waves_offset_deg: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.external_force import ExternalForce # noqa: PLC0415
        from ..models.level_3_options import Level3Options # noqa: PLC0415
        from ..models.link import Link # noqa: PLC0415
        from ..models.relation_row import RelationRow # noqa: PLC0415
        from ..models.study_axis import StudyAxis # noqa: PLC0415
        from ..models.study_request_directions_deg_type_1 import StudyRequestDirectionsDegType1 # noqa: PLC0415
        from ..models.study_request_headings_deg_type_1 import StudyRequestHeadingsDegType1 # noqa: PLC0415
        axes = []
        for axes_item_data in self.axes:
            axes_item = axes_item_data.to_dict()
            axes.append(axes_item)



        kind = self.kind.value

        vessel = self.vessel

        current_offset_deg: float | None | Unset
        if isinstance(self.current_offset_deg, Unset):
            current_offset_deg = UNSET
        else:
            current_offset_deg = self.current_offset_deg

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

        dynamic_factor: float | None | Unset
        if isinstance(self.dynamic_factor, Unset):
            dynamic_factor = UNSET
        else:
            dynamic_factor = self.dynamic_factor

        edition: str | Unset = UNSET
        if not isinstance(self.edition, Unset):
            edition = self.edition.value


        external: dict[str, Any] | None | Unset
        if isinstance(self.external, Unset):
            external = UNSET
        elif isinstance(self.external, ExternalForce):
            external = self.external.to_dict()
        else:
            external = self.external

        failures: bool | None | Unset
        if isinstance(self.failures, Unset):
            failures = UNSET
        else:
            failures = self.failures

        headings_deg: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.headings_deg, Unset):
            headings_deg = UNSET
        elif isinstance(self.headings_deg, list):
            headings_deg = self.headings_deg


        elif isinstance(self.headings_deg, StudyRequestHeadingsDegType1):
            headings_deg = self.headings_deg.to_dict()
        else:
            headings_deg = self.headings_deg

        hindcast: None | str | Unset
        if isinstance(self.hindcast, Unset):
            hindcast = UNSET
        else:
            hindcast = self.hindcast

        level3: dict[str, Any] | None | Unset
        if isinstance(self.level3, Unset):
            level3 = UNSET
        elif isinstance(self.level3, Level3Options):
            level3 = self.level3.to_dict()
        else:
            level3 = self.level3

        links: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.links, Unset):
            links = []
            for links_item_data in self.links:
                links_item = links_item_data.to_dict()
                links.append(links_item)



        objective: str | Unset = UNSET
        if not isinstance(self.objective, Unset):
            objective = self.objective.value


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

        site: None | str | Unset
        if isinstance(self.site, Unset):
            site = UNSET
        else:
            site = self.site

        target: None | str | Unset
        if isinstance(self.target, Unset):
            target = UNSET
        else:
            target = self.target

        utilisation_limit: float | None | Unset
        if isinstance(self.utilisation_limit, Unset):
            utilisation_limit = UNSET
        else:
            utilisation_limit = self.utilisation_limit

        waves_offset_deg: float | None | Unset
        if isinstance(self.waves_offset_deg, Unset):
            waves_offset_deg = UNSET
        else:
            waves_offset_deg = self.waves_offset_deg


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "axes": axes,
            "kind": kind,
            "vessel": vessel,
        })
        if current_offset_deg is not UNSET:
            field_dict["current_offset_deg"] = current_offset_deg
        if design is not UNSET:
            field_dict["design"] = design
        if details is not UNSET:
            field_dict["details"] = details
        if directions_deg is not UNSET:
            field_dict["directions_deg"] = directions_deg
        if dynamic_factor is not UNSET:
            field_dict["dynamic_factor"] = dynamic_factor
        if edition is not UNSET:
            field_dict["edition"] = edition
        if external is not UNSET:
            field_dict["external"] = external
        if failures is not UNSET:
            field_dict["failures"] = failures
        if headings_deg is not UNSET:
            field_dict["headings_deg"] = headings_deg
        if hindcast is not UNSET:
            field_dict["hindcast"] = hindcast
        if level3 is not UNSET:
            field_dict["level3"] = level3
        if links is not UNSET:
            field_dict["links"] = links
        if objective is not UNSET:
            field_dict["objective"] = objective
        if relation is not UNSET:
            field_dict["relation"] = relation
        if resolution is not UNSET:
            field_dict["resolution"] = resolution
        if revision is not UNSET:
            field_dict["revision"] = revision
        if site is not UNSET:
            field_dict["site"] = site
        if target is not UNSET:
            field_dict["target"] = target
        if utilisation_limit is not UNSET:
            field_dict["utilisation_limit"] = utilisation_limit
        if waves_offset_deg is not UNSET:
            field_dict["waves_offset_deg"] = waves_offset_deg

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.external_force import ExternalForce # noqa: PLC0415
        from ..models.level_3_options import Level3Options # noqa: PLC0415
        from ..models.link import Link # noqa: PLC0415
        from ..models.relation_row import RelationRow # noqa: PLC0415
        from ..models.study_axis import StudyAxis # noqa: PLC0415
        from ..models.study_request_directions_deg_type_1 import StudyRequestDirectionsDegType1 # noqa: PLC0415
        from ..models.study_request_headings_deg_type_1 import StudyRequestHeadingsDegType1 # noqa: PLC0415
        d = dict(src_dict)
        axes = []
        _axes = d.pop("axes")
        for axes_item_data in (_axes):
            axes_item = StudyAxis.from_dict(axes_item_data)



            axes.append(axes_item)


        kind = StudyTag(d.pop("kind"))




        vessel = d.pop("vessel")

        def _parse_current_offset_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        current_offset_deg = _parse_current_offset_deg(d.pop("current_offset_deg", UNSET))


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


        def _parse_dynamic_factor(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        dynamic_factor = _parse_dynamic_factor(d.pop("dynamic_factor", UNSET))


        _edition = d.pop("edition", UNSET)
        edition: Edition | Unset
        if isinstance(_edition,  Unset):
            edition = UNSET
        else:
            edition = Edition(_edition)




        def _parse_external(data: object) -> ExternalForce | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                external_type_0 = ExternalForce.from_dict(data)



                return external_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ExternalForce | None | Unset, data)

        external = _parse_external(d.pop("external", UNSET))


        def _parse_failures(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        failures = _parse_failures(d.pop("failures", UNSET))


        def _parse_headings_deg(data: object) -> list[float] | None | StudyRequestHeadingsDegType1 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                headings_deg_type_0 = cast(list[float], data)

                return headings_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                headings_deg_type_1 = StudyRequestHeadingsDegType1.from_dict(data)



                return headings_deg_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | StudyRequestHeadingsDegType1 | Unset, data)

        headings_deg = _parse_headings_deg(d.pop("headings_deg", UNSET))


        def _parse_hindcast(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        hindcast = _parse_hindcast(d.pop("hindcast", UNSET))


        def _parse_level3(data: object) -> Level3Options | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                level3_type_0 = Level3Options.from_dict(data)



                return level3_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Level3Options | None | Unset, data)

        level3 = _parse_level3(d.pop("level3", UNSET))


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


        def _parse_site(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        site = _parse_site(d.pop("site", UNSET))


        def _parse_target(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        target = _parse_target(d.pop("target", UNSET))


        def _parse_utilisation_limit(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        utilisation_limit = _parse_utilisation_limit(d.pop("utilisation_limit", UNSET))


        def _parse_waves_offset_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        waves_offset_deg = _parse_waves_offset_deg(d.pop("waves_offset_deg", UNSET))


        study_request = cls(
            axes=axes,
            kind=kind,
            vessel=vessel,
            current_offset_deg=current_offset_deg,
            design=design,
            details=details,
            directions_deg=directions_deg,
            dynamic_factor=dynamic_factor,
            edition=edition,
            external=external,
            failures=failures,
            headings_deg=headings_deg,
            hindcast=hindcast,
            level3=level3,
            links=links,
            objective=objective,
            relation=relation,
            resolution=resolution,
            revision=revision,
            site=site,
            target=target,
            utilisation_limit=utilisation_limit,
            waves_offset_deg=waves_offset_deg,
        )

        return study_request

