from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="SensorSpec")



@_attrs_define
class SensorSpec:
    """ Noise and delay of the position reference and the gyro compass.

        Attributes:
            delay_s (float | Unset): Delay of every measurement, s.
            heading_noise_deg (float | Unset): Standard deviation of the heading noise, deg.
            position_noise_m (float | Unset): Standard deviation of the noise on each of x and y, m.
     """

    delay_s: float | Unset = UNSET
    heading_noise_deg: float | Unset = UNSET
    position_noise_m: float | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        delay_s = self.delay_s

        heading_noise_deg = self.heading_noise_deg

        position_noise_m = self.position_noise_m


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if delay_s is not UNSET:
            field_dict["delay_s"] = delay_s
        if heading_noise_deg is not UNSET:
            field_dict["heading_noise_deg"] = heading_noise_deg
        if position_noise_m is not UNSET:
            field_dict["position_noise_m"] = position_noise_m

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        delay_s = d.pop("delay_s", UNSET)

        heading_noise_deg = d.pop("heading_noise_deg", UNSET)

        position_noise_m = d.pop("position_noise_m", UNSET)

        sensor_spec = cls(
            delay_s=delay_s,
            heading_noise_deg=heading_noise_deg,
            position_noise_m=position_noise_m,
        )

        return sensor_spec

