from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.edition import Edition
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.case import Case
  from ..models.environment_doc import EnvironmentDoc
  from ..models.failure import Failure
  from ..models.hull_summary import HullSummary
  from ..models.numbers import Numbers
  from ..models.thruster_summary import ThrusterSummary
  from ..models.worst_case import WorstCase





T = TypeVar("T", bound="Level1Report")



@_attrs_define
class Level1Report:
    """ The whole Level 1 result (the `dpcap level1` and `GET /api/v1/vessels/{name}/level1` JSON).

        Attributes:
            directions_deg (list[float]): Environmental directions (coming from, clockwise from the bow), deg.
            edition (Edition): Which text of DNV-ST-0111 a computation follows where the editions differ (cycloidal eta1,
                permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
            environment (list[EnvironmentDoc]): Table 2-1 at the vessel's scale.
            failures (list[Failure]): One per redundancy group lost.
            froude_scale (float):
            hull (HullSummary): Table A-2 as used.
            intact (Case): One condition (intact, or a group lost) over all directions.
            notation (str): e.g. "DP capability-L1(9, 7, 5, 2)"
            numbers (Numbers): A, B, C, D of the notation (C, D null when NA).
            simulatable (bool): Whether the vessel also has the time-domain data (it can be simulated).
            thrusters (list[ThrusterSummary]):
            vessel (str):
            dynamic_factor (float | Unset): The factor the loads were taken with: the standard's 1.25 unless asked
                otherwise.
            worst_case (None | Unset | WorstCase):
     """

    directions_deg: list[float]
    edition: Edition
    environment: list[EnvironmentDoc]
    failures: list[Failure]
    froude_scale: float
    hull: HullSummary
    intact: Case
    notation: str
    numbers: Numbers
    simulatable: bool
    thrusters: list[ThrusterSummary]
    vessel: str
    dynamic_factor: float | Unset = UNSET
    worst_case: None | Unset | WorstCase = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.case import Case # noqa: PLC0415
        from ..models.environment_doc import EnvironmentDoc # noqa: PLC0415
        from ..models.failure import Failure # noqa: PLC0415
        from ..models.hull_summary import HullSummary # noqa: PLC0415
        from ..models.numbers import Numbers # noqa: PLC0415
        from ..models.thruster_summary import ThrusterSummary # noqa: PLC0415
        from ..models.worst_case import WorstCase # noqa: PLC0415
        directions_deg = self.directions_deg



        edition = self.edition.value

        environment = []
        for environment_item_data in self.environment:
            environment_item = environment_item_data.to_dict()
            environment.append(environment_item)



        failures = []
        for failures_item_data in self.failures:
            failures_item = failures_item_data.to_dict()
            failures.append(failures_item)



        froude_scale = self.froude_scale

        hull = self.hull.to_dict()

        intact = self.intact.to_dict()

        notation = self.notation

        numbers = self.numbers.to_dict()

        simulatable = self.simulatable

        thrusters = []
        for thrusters_item_data in self.thrusters:
            thrusters_item = thrusters_item_data.to_dict()
            thrusters.append(thrusters_item)



        vessel = self.vessel

        dynamic_factor = self.dynamic_factor

        worst_case: dict[str, Any] | None | Unset
        if isinstance(self.worst_case, Unset):
            worst_case = UNSET
        elif isinstance(self.worst_case, WorstCase):
            worst_case = self.worst_case.to_dict()
        else:
            worst_case = self.worst_case


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "directions_deg": directions_deg,
            "edition": edition,
            "environment": environment,
            "failures": failures,
            "froude_scale": froude_scale,
            "hull": hull,
            "intact": intact,
            "notation": notation,
            "numbers": numbers,
            "simulatable": simulatable,
            "thrusters": thrusters,
            "vessel": vessel,
        })
        if dynamic_factor is not UNSET:
            field_dict["dynamic_factor"] = dynamic_factor
        if worst_case is not UNSET:
            field_dict["worst_case"] = worst_case

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case import Case # noqa: PLC0415
        from ..models.environment_doc import EnvironmentDoc # noqa: PLC0415
        from ..models.failure import Failure # noqa: PLC0415
        from ..models.hull_summary import HullSummary # noqa: PLC0415
        from ..models.numbers import Numbers # noqa: PLC0415
        from ..models.thruster_summary import ThrusterSummary # noqa: PLC0415
        from ..models.worst_case import WorstCase # noqa: PLC0415
        d = dict(src_dict)
        directions_deg = cast(list[float], d.pop("directions_deg"))


        edition = Edition(d.pop("edition"))




        environment = []
        _environment = d.pop("environment")
        for environment_item_data in (_environment):
            environment_item = EnvironmentDoc.from_dict(environment_item_data)



            environment.append(environment_item)


        failures = []
        _failures = d.pop("failures")
        for failures_item_data in (_failures):
            failures_item = Failure.from_dict(failures_item_data)



            failures.append(failures_item)


        froude_scale = d.pop("froude_scale")

        hull = HullSummary.from_dict(d.pop("hull"))




        intact = Case.from_dict(d.pop("intact"))




        notation = d.pop("notation")

        numbers = Numbers.from_dict(d.pop("numbers"))




        simulatable = d.pop("simulatable")

        thrusters = []
        _thrusters = d.pop("thrusters")
        for thrusters_item_data in (_thrusters):
            thrusters_item = ThrusterSummary.from_dict(thrusters_item_data)



            thrusters.append(thrusters_item)


        vessel = d.pop("vessel")

        dynamic_factor = d.pop("dynamic_factor", UNSET)

        def _parse_worst_case(data: object) -> None | Unset | WorstCase:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                worst_case_type_0 = WorstCase.from_dict(data)



                return worst_case_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | WorstCase, data)

        worst_case = _parse_worst_case(d.pop("worst_case", UNSET))


        level_1_report = cls(
            directions_deg=directions_deg,
            edition=edition,
            environment=environment,
            failures=failures,
            froude_scale=froude_scale,
            hull=hull,
            intact=intact,
            notation=notation,
            numbers=numbers,
            simulatable=simulatable,
            thrusters=thrusters,
            vessel=vessel,
            dynamic_factor=dynamic_factor,
            worst_case=worst_case,
        )


        level_1_report.additional_properties = d
        return level_1_report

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
