from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.sensor_spec import SensorSpec
  from ..models.spectrum_type_0 import SpectrumType0
  from ..models.spectrum_type_1 import SpectrumType1
  from ..models.spectrum_type_2 import SpectrumType2
  from ..models.wave_spectrum_type_0 import WaveSpectrumType0
  from ..models.wave_spectrum_type_1 import WaveSpectrumType1





T = TypeVar("T", bound="Level3Options")



@_attrs_define
class Level3Options:
    """ How a Level 3 study runs.

        Attributes:
            directions_deg (list[float] | Unset): Environmental directions (from, clockwise from the bow), deg; absent: 0 to
                350 by 10.
            dt_s (float | None | Unset): Integration step, s; absent: 0.2 s Froude-scaled (0.02 s for the tug).
            duration_s (float | None | Unset): Simulated time per case, s; absent: 3 h Froude-scaled.
            failure_at_s (float | None | Unset): When the group is lost, s; absent: 600 s Froude-scaled, after DP has
                settled.
            failures (bool | Unset): Also run one case per redundancy group lost.
            gusts (bool | Unset): Gusts on the mean wind (off: constant wind).
            resolution_mps (float | Unset): Bisection resolution of the limiting wind, m/s (full scale; Froude-scaled).
            seeds (int | Unset): Realisations per wind speed (the standard: at least 3).
            sensors (None | SensorSpec | Unset):
            slow_drift (bool | Unset): Slowly varying wave drift on the mean drift (off: the mean drift only).
            wave_spectrum (Unset | WaveSpectrumType0 | WaveSpectrumType1):
            wind_spectrum (None | SpectrumType0 | SpectrumType1 | SpectrumType2 | Unset):
     """

    directions_deg: list[float] | Unset = UNSET
    dt_s: float | None | Unset = UNSET
    duration_s: float | None | Unset = UNSET
    failure_at_s: float | None | Unset = UNSET
    failures: bool | Unset = UNSET
    gusts: bool | Unset = UNSET
    resolution_mps: float | Unset = UNSET
    seeds: int | Unset = UNSET
    sensors: None | SensorSpec | Unset = UNSET
    slow_drift: bool | Unset = UNSET
    wave_spectrum: Unset | WaveSpectrumType0 | WaveSpectrumType1 = UNSET
    wind_spectrum: None | SpectrumType0 | SpectrumType1 | SpectrumType2 | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.sensor_spec import SensorSpec # noqa: PLC0415
        from ..models.spectrum_type_0 import SpectrumType0 # noqa: PLC0415
        from ..models.spectrum_type_1 import SpectrumType1 # noqa: PLC0415
        from ..models.spectrum_type_2 import SpectrumType2 # noqa: PLC0415
        from ..models.wave_spectrum_type_0 import WaveSpectrumType0 # noqa: PLC0415
        from ..models.wave_spectrum_type_1 import WaveSpectrumType1 # noqa: PLC0415
        directions_deg: list[float] | Unset = UNSET
        if not isinstance(self.directions_deg, Unset):
            directions_deg = self.directions_deg



        dt_s: float | None | Unset
        if isinstance(self.dt_s, Unset):
            dt_s = UNSET
        else:
            dt_s = self.dt_s

        duration_s: float | None | Unset
        if isinstance(self.duration_s, Unset):
            duration_s = UNSET
        else:
            duration_s = self.duration_s

        failure_at_s: float | None | Unset
        if isinstance(self.failure_at_s, Unset):
            failure_at_s = UNSET
        else:
            failure_at_s = self.failure_at_s

        failures = self.failures

        gusts = self.gusts

        resolution_mps = self.resolution_mps

        seeds = self.seeds

        sensors: dict[str, Any] | None | Unset
        if isinstance(self.sensors, Unset):
            sensors = UNSET
        elif isinstance(self.sensors, SensorSpec):
            sensors = self.sensors.to_dict()
        else:
            sensors = self.sensors

        slow_drift = self.slow_drift

        wave_spectrum: dict[str, Any] | Unset
        if isinstance(self.wave_spectrum, Unset):
            wave_spectrum = UNSET
        elif isinstance(self.wave_spectrum, WaveSpectrumType0):
            wave_spectrum = self.wave_spectrum.to_dict()
        else:
            wave_spectrum = self.wave_spectrum.to_dict()


        wind_spectrum: dict[str, Any] | None | Unset
        if isinstance(self.wind_spectrum, Unset):
            wind_spectrum = UNSET
        elif isinstance(self.wind_spectrum, SpectrumType0):
            wind_spectrum = self.wind_spectrum.to_dict()
        elif isinstance(self.wind_spectrum, SpectrumType1):
            wind_spectrum = self.wind_spectrum.to_dict()
        elif isinstance(self.wind_spectrum, SpectrumType2):
            wind_spectrum = self.wind_spectrum.to_dict()
        else:
            wind_spectrum = self.wind_spectrum


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if directions_deg is not UNSET:
            field_dict["directions_deg"] = directions_deg
        if dt_s is not UNSET:
            field_dict["dt_s"] = dt_s
        if duration_s is not UNSET:
            field_dict["duration_s"] = duration_s
        if failure_at_s is not UNSET:
            field_dict["failure_at_s"] = failure_at_s
        if failures is not UNSET:
            field_dict["failures"] = failures
        if gusts is not UNSET:
            field_dict["gusts"] = gusts
        if resolution_mps is not UNSET:
            field_dict["resolution_mps"] = resolution_mps
        if seeds is not UNSET:
            field_dict["seeds"] = seeds
        if sensors is not UNSET:
            field_dict["sensors"] = sensors
        if slow_drift is not UNSET:
            field_dict["slow_drift"] = slow_drift
        if wave_spectrum is not UNSET:
            field_dict["wave_spectrum"] = wave_spectrum
        if wind_spectrum is not UNSET:
            field_dict["wind_spectrum"] = wind_spectrum

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.sensor_spec import SensorSpec # noqa: PLC0415
        from ..models.spectrum_type_0 import SpectrumType0 # noqa: PLC0415
        from ..models.spectrum_type_1 import SpectrumType1 # noqa: PLC0415
        from ..models.spectrum_type_2 import SpectrumType2 # noqa: PLC0415
        from ..models.wave_spectrum_type_0 import WaveSpectrumType0 # noqa: PLC0415
        from ..models.wave_spectrum_type_1 import WaveSpectrumType1 # noqa: PLC0415
        d = dict(src_dict)
        directions_deg = cast(list[float], d.pop("directions_deg", UNSET))


        def _parse_dt_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        dt_s = _parse_dt_s(d.pop("dt_s", UNSET))


        def _parse_duration_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        duration_s = _parse_duration_s(d.pop("duration_s", UNSET))


        def _parse_failure_at_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        failure_at_s = _parse_failure_at_s(d.pop("failure_at_s", UNSET))


        failures = d.pop("failures", UNSET)

        gusts = d.pop("gusts", UNSET)

        resolution_mps = d.pop("resolution_mps", UNSET)

        seeds = d.pop("seeds", UNSET)

        def _parse_sensors(data: object) -> None | SensorSpec | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                sensors_type_0 = SensorSpec.from_dict(data)



                return sensors_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SensorSpec | Unset, data)

        sensors = _parse_sensors(d.pop("sensors", UNSET))


        slow_drift = d.pop("slow_drift", UNSET)

        def _parse_wave_spectrum(data: object) -> Unset | WaveSpectrumType0 | WaveSpectrumType1:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_wave_spectrum_type_0 = WaveSpectrumType0.from_dict(data)



                return componentsschemas_wave_spectrum_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_wave_spectrum_type_1 = WaveSpectrumType1.from_dict(data)



            return componentsschemas_wave_spectrum_type_1

        wave_spectrum = _parse_wave_spectrum(d.pop("wave_spectrum", UNSET))


        def _parse_wind_spectrum(data: object) -> None | SpectrumType0 | SpectrumType1 | SpectrumType2 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_spectrum_type_0 = SpectrumType0.from_dict(data)



                return componentsschemas_spectrum_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_spectrum_type_1 = SpectrumType1.from_dict(data)



                return componentsschemas_spectrum_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_spectrum_type_2 = SpectrumType2.from_dict(data)



                return componentsschemas_spectrum_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SpectrumType0 | SpectrumType1 | SpectrumType2 | Unset, data)

        wind_spectrum = _parse_wind_spectrum(d.pop("wind_spectrum", UNSET))


        level_3_options = cls(
            directions_deg=directions_deg,
            dt_s=dt_s,
            duration_s=duration_s,
            failure_at_s=failure_at_s,
            failures=failures,
            gusts=gusts,
            resolution_mps=resolution_mps,
            seeds=seeds,
            sensors=sensors,
            slow_drift=slow_drift,
            wave_spectrum=wave_spectrum,
            wind_spectrum=wind_spectrum,
        )

        return level_3_options

