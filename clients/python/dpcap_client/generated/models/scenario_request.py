from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.scenario_request_scenario_type_0 import ScenarioRequestScenarioType0
from ..models.scenario_tag import ScenarioTag
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.scenario_request_scenario_type_1 import ScenarioRequestScenarioType1





T = TypeVar("T", bound="ScenarioRequest")



@_attrs_define
class ScenarioRequest:
    """ A scenario: one time-domain run.

        Attributes:
            kind (ScenarioTag): The `kind` of a scenario request: `"scenario"`.
            scenario (ScenarioRequestScenarioType0 | ScenarioRequestScenarioType1):
            revision (int | None | Unset): The vessel's revision (default: the newest).
            vessel (None | str | Unset): The stored vessel to run it on (default: the scenario's own `vessel`).
     """

    kind: ScenarioTag
    scenario: ScenarioRequestScenarioType0 | ScenarioRequestScenarioType1
    revision: int | None | Unset = UNSET
    vessel: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.scenario_request_scenario_type_1 import ScenarioRequestScenarioType1 # noqa: PLC0415
        kind = self.kind.value

        scenario: dict[str, Any] | str
        if isinstance(self.scenario, ScenarioRequestScenarioType0):
            scenario = self.scenario.value
        else:
            scenario = self.scenario.to_dict()


        revision: int | None | Unset
        if isinstance(self.revision, Unset):
            revision = UNSET
        else:
            revision = self.revision

        vessel: None | str | Unset
        if isinstance(self.vessel, Unset):
            vessel = UNSET
        else:
            vessel = self.vessel


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "kind": kind,
            "scenario": scenario,
        })
        if revision is not UNSET:
            field_dict["revision"] = revision
        if vessel is not UNSET:
            field_dict["vessel"] = vessel

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.scenario_request_scenario_type_1 import ScenarioRequestScenarioType1 # noqa: PLC0415
        d = dict(src_dict)
        kind = ScenarioTag(d.pop("kind"))




        def _parse_scenario(data: object) -> ScenarioRequestScenarioType0 | ScenarioRequestScenarioType1:
            try:
                if not isinstance(data, str):
                    raise TypeError()
                scenario_type_0 = ScenarioRequestScenarioType0(data)



                return scenario_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            scenario_type_1 = ScenarioRequestScenarioType1.from_dict(data)



            return scenario_type_1

        scenario = _parse_scenario(d.pop("scenario"))


        def _parse_revision(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        revision = _parse_revision(d.pop("revision", UNSET))


        def _parse_vessel(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        vessel = _parse_vessel(d.pop("vessel", UNSET))


        scenario_request = cls(
            kind=kind,
            scenario=scenario,
            revision=revision,
            vessel=vessel,
        )

        return scenario_request

