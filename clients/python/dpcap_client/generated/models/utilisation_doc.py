from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.envelope import Envelope
  from ..models.weather_input import WeatherInput





T = TypeVar("T", bound="UtilisationDoc")



@_attrs_define
class UtilisationDoc:
    """ The utilisation envelope of one weather state.

        Attributes:
            conventions (str):
            failures (list[Envelope]): One per redundancy group lost (with `failures`).
            headings_deg (list[float]):
            intact (Envelope): One condition's utilisation at every heading of one weather state (IMCA M 140's envelope),
                its best heading and its safe sectors.
            revision (int):
            thrusters (list[str]): The vessel's thrusters, in the order of each heading's `thrusters`.
            utilisation_limit (float):
            vessel (str):
            weather (WeatherInput): A weather state as a person gives one: directions in deg (FROM, nautical), the waves'
                and the
                current's the wind's where not given. The command line's `dpcap utilisation` and the API's
                `/utilisation` take it; their answers echo it resolved.
     """

    conventions: str
    failures: list[Envelope]
    headings_deg: list[float]
    intact: Envelope
    revision: int
    thrusters: list[str]
    utilisation_limit: float
    vessel: str
    weather: WeatherInput
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.envelope import Envelope # noqa: PLC0415
        from ..models.weather_input import WeatherInput # noqa: PLC0415
        conventions = self.conventions

        failures = []
        for failures_item_data in self.failures:
            failures_item = failures_item_data.to_dict()
            failures.append(failures_item)



        headings_deg = self.headings_deg



        intact = self.intact.to_dict()

        revision = self.revision

        thrusters = self.thrusters



        utilisation_limit = self.utilisation_limit

        vessel = self.vessel

        weather = self.weather.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "conventions": conventions,
            "failures": failures,
            "headings_deg": headings_deg,
            "intact": intact,
            "revision": revision,
            "thrusters": thrusters,
            "utilisation_limit": utilisation_limit,
            "vessel": vessel,
            "weather": weather,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.envelope import Envelope # noqa: PLC0415
        from ..models.weather_input import WeatherInput # noqa: PLC0415
        d = dict(src_dict)
        conventions = d.pop("conventions")

        failures = []
        _failures = d.pop("failures")
        for failures_item_data in (_failures):
            failures_item = Envelope.from_dict(failures_item_data)



            failures.append(failures_item)


        headings_deg = cast(list[float], d.pop("headings_deg"))


        intact = Envelope.from_dict(d.pop("intact"))




        revision = d.pop("revision")

        thrusters = cast(list[str], d.pop("thrusters"))


        utilisation_limit = d.pop("utilisation_limit")

        vessel = d.pop("vessel")

        weather = WeatherInput.from_dict(d.pop("weather"))




        utilisation_doc = cls(
            conventions=conventions,
            failures=failures,
            headings_deg=headings_deg,
            intact=intact,
            revision=revision,
            thrusters=thrusters,
            utilisation_limit=utilisation_limit,
            vessel=vessel,
            weather=weather,
        )


        utilisation_doc.additional_properties = d
        return utilisation_doc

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
