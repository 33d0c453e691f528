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
  from ..models.axis import Axis
  from ..models.figure import Figure
  from ..models.least import Least
  from ..models.least_power import LeastPower
  from ..models.link import Link
  from ..models.notation_target import NotationTarget
  from ..models.target_type_1 import TargetType1
  from ..models.target_type_2 import TargetType2
  from ..models.tornado import Tornado
  from ..models.variant import Variant





T = TypeVar("T", bound="StudyReport")



@_attrs_define
class StudyReport:
    """ A study's answer (the `dpcap study` JSON).

        Attributes:
            axes (list[Axis]):
            design (str): `full`, `sobol:N`, `latin:N` or `tornado`. Example: full.
            directions_deg (list[float]): The directions of every variant's per-direction arrays, deg: Level 1's and Level
                2-Site's (the wind from, relative to the bow), or operability's headings (from north).
            edition (Edition): Which text of DNV-ST-0111 a computation follows where the editions differ (cycloidal eta1,
                permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
            figure (Figure): What a study's figure is, for the charts' labels.
            links (list[Link]):
            objective (str):
            variants (list[Variant]):
            vessel (str):
            least (Least | None | Unset):
            least_power (LeastPower | None | Unset):
            pareto (list[int] | Unset): The variants (indices) on the Pareto front of installed power against the study's
                `figure`, by increasing power.
            resolution (float | None | Unset): The width the least value's bracket was narrowed to, in the axis's unit.
            target (None | NotationTarget | TargetType1 | TargetType2 | Unset):
            tornado (None | Tornado | Unset):
     """

    axes: list[Axis]
    design: str
    directions_deg: list[float]
    edition: Edition
    figure: Figure
    links: list[Link]
    objective: str
    variants: list[Variant]
    vessel: str
    least: Least | None | Unset = UNSET
    least_power: LeastPower | None | Unset = UNSET
    pareto: list[int] | Unset = UNSET
    resolution: float | None | Unset = UNSET
    target: None | NotationTarget | TargetType1 | TargetType2 | Unset = UNSET
    tornado: None | Tornado | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.axis import Axis # noqa: PLC0415
        from ..models.figure import Figure # noqa: PLC0415
        from ..models.least import Least # noqa: PLC0415
        from ..models.least_power import LeastPower # noqa: PLC0415
        from ..models.link import Link # noqa: PLC0415
        from ..models.notation_target import NotationTarget # noqa: PLC0415
        from ..models.target_type_1 import TargetType1 # noqa: PLC0415
        from ..models.target_type_2 import TargetType2 # noqa: PLC0415
        from ..models.tornado import Tornado # noqa: PLC0415
        from ..models.variant import Variant # noqa: PLC0415
        axes = []
        for axes_item_data in self.axes:
            axes_item = axes_item_data.to_dict()
            axes.append(axes_item)



        design = self.design

        directions_deg = self.directions_deg



        edition = self.edition.value

        figure = self.figure.to_dict()

        links = []
        for links_item_data in self.links:
            links_item = links_item_data.to_dict()
            links.append(links_item)



        objective = self.objective

        variants = []
        for variants_item_data in self.variants:
            variants_item = variants_item_data.to_dict()
            variants.append(variants_item)



        vessel = self.vessel

        least: dict[str, Any] | None | Unset
        if isinstance(self.least, Unset):
            least = UNSET
        elif isinstance(self.least, Least):
            least = self.least.to_dict()
        else:
            least = self.least

        least_power: dict[str, Any] | None | Unset
        if isinstance(self.least_power, Unset):
            least_power = UNSET
        elif isinstance(self.least_power, LeastPower):
            least_power = self.least_power.to_dict()
        else:
            least_power = self.least_power

        pareto: list[int] | Unset = UNSET
        if not isinstance(self.pareto, Unset):
            pareto = self.pareto



        resolution: float | None | Unset
        if isinstance(self.resolution, Unset):
            resolution = UNSET
        else:
            resolution = self.resolution

        target: dict[str, Any] | None | Unset
        if isinstance(self.target, Unset):
            target = UNSET
        elif isinstance(self.target, NotationTarget):
            target = self.target.to_dict()
        elif isinstance(self.target, TargetType1):
            target = self.target.to_dict()
        elif isinstance(self.target, TargetType2):
            target = self.target.to_dict()
        else:
            target = self.target

        tornado: dict[str, Any] | None | Unset
        if isinstance(self.tornado, Unset):
            tornado = UNSET
        elif isinstance(self.tornado, Tornado):
            tornado = self.tornado.to_dict()
        else:
            tornado = self.tornado


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "axes": axes,
            "design": design,
            "directions_deg": directions_deg,
            "edition": edition,
            "figure": figure,
            "links": links,
            "objective": objective,
            "variants": variants,
            "vessel": vessel,
        })
        if least is not UNSET:
            field_dict["least"] = least
        if least_power is not UNSET:
            field_dict["least_power"] = least_power
        if pareto is not UNSET:
            field_dict["pareto"] = pareto
        if resolution is not UNSET:
            field_dict["resolution"] = resolution
        if target is not UNSET:
            field_dict["target"] = target
        if tornado is not UNSET:
            field_dict["tornado"] = tornado

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.axis import Axis # noqa: PLC0415
        from ..models.figure import Figure # noqa: PLC0415
        from ..models.least import Least # noqa: PLC0415
        from ..models.least_power import LeastPower # noqa: PLC0415
        from ..models.link import Link # noqa: PLC0415
        from ..models.notation_target import NotationTarget # noqa: PLC0415
        from ..models.target_type_1 import TargetType1 # noqa: PLC0415
        from ..models.target_type_2 import TargetType2 # noqa: PLC0415
        from ..models.tornado import Tornado # noqa: PLC0415
        from ..models.variant import Variant # noqa: PLC0415
        d = dict(src_dict)
        axes = []
        _axes = d.pop("axes")
        for axes_item_data in (_axes):
            axes_item = Axis.from_dict(axes_item_data)



            axes.append(axes_item)


        design = d.pop("design")

        directions_deg = cast(list[float], d.pop("directions_deg"))


        edition = Edition(d.pop("edition"))




        figure = Figure.from_dict(d.pop("figure"))




        links = []
        _links = d.pop("links")
        for links_item_data in (_links):
            links_item = Link.from_dict(links_item_data)



            links.append(links_item)


        objective = d.pop("objective")

        variants = []
        _variants = d.pop("variants")
        for variants_item_data in (_variants):
            variants_item = Variant.from_dict(variants_item_data)



            variants.append(variants_item)


        vessel = d.pop("vessel")

        def _parse_least(data: object) -> Least | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                least_type_0 = Least.from_dict(data)



                return least_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Least | None | Unset, data)

        least = _parse_least(d.pop("least", UNSET))


        def _parse_least_power(data: object) -> LeastPower | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                least_power_type_0 = LeastPower.from_dict(data)



                return least_power_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(LeastPower | None | Unset, data)

        least_power = _parse_least_power(d.pop("least_power", UNSET))


        pareto = cast(list[int], d.pop("pareto", UNSET))


        def _parse_resolution(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        resolution = _parse_resolution(d.pop("resolution", UNSET))


        def _parse_target(data: object) -> None | NotationTarget | TargetType1 | TargetType2 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_target_type_0 = NotationTarget.from_dict(data)



                return componentsschemas_target_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_target_type_1 = TargetType1.from_dict(data)



                return componentsschemas_target_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_target_type_2 = TargetType2.from_dict(data)



                return componentsschemas_target_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | NotationTarget | TargetType1 | TargetType2 | Unset, data)

        target = _parse_target(d.pop("target", UNSET))


        def _parse_tornado(data: object) -> None | Tornado | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                tornado_type_0 = Tornado.from_dict(data)



                return tornado_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Tornado | Unset, data)

        tornado = _parse_tornado(d.pop("tornado", UNSET))


        study_report = cls(
            axes=axes,
            design=design,
            directions_deg=directions_deg,
            edition=edition,
            figure=figure,
            links=links,
            objective=objective,
            variants=variants,
            vessel=vessel,
            least=least,
            least_power=least_power,
            pareto=pareto,
            resolution=resolution,
            target=target,
            tornado=tornado,
        )


        study_report.additional_properties = d
        return study_report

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
