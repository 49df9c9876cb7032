"""Control tables of the four motor models an Orcahand uses, as data.

One table per model serves both sides of the wire: the drivers look up addresses, sizes and encodings here, and
the emulator lays out its memory from the same rows, so a wrong address is wrong in one place and the official
SDKs (which carry their own addresses) catch it in the tests.

Facts come from the ROBOTIS e-manual pages for XC330-T288-T / XC430-T240BB-T and from the Feetech STS/HLS tables
(see ``shared/reference/teleop-and-motors.md`` §6).  Notable differences the code must respect:

* XC430-T240BB has **no** Current_Limit (38) and **no** Goal_Current (102); its 126 is *Present_Load* (0.1 %).
* Feetech values are sign-magnitude (bit 15 for positions and speeds, bit 11 for Homing_Offset), not two's
  complement; Present_Position = actual - Homing_Offset.
* Feetech baud codes 5..7 are 76800/57600/38400 (the Feetech SDK), not lerobot's 57600/38400/19200.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

from orca.errors import OrcaError

Family = Literal["dynamixel", "feetech"]


class UnsupportedBaudRate(OrcaError, ValueError):
    """A baud rate the motor model has no code for (a user error: the CLI prints it as one line)."""


@dataclass(frozen=True)
class Register:
    """One row of a control table.

    ``signed`` means two's complement (Dynamixel); ``sign_bit`` means sign-magnitude at that bit (Feetech).
    ``eeprom`` rows are persistent and (on Dynamixel) writable only while torque is off.
    """

    name: str
    address: int
    size: int
    default: int = 0
    writable: bool = True
    eeprom: bool = False
    signed: bool = False
    sign_bit: int | None = None
    minimum: int | None = None
    maximum: int | None = None

    def encode(self, value: int) -> bytes:
        """The little-endian bytes for ``value`` (range is checked by :meth:`check`)."""
        v = int(value)
        if self.sign_bit is not None:
            v = (-v) | (1 << self.sign_bit) if v < 0 else v
        elif v < 0:
            v &= (1 << (8 * self.size)) - 1
        return v.to_bytes(self.size, "little")

    def decode(self, data: bytes | bytearray | memoryview) -> int:
        v = int.from_bytes(data[: self.size], "little")
        if self.sign_bit is not None:
            if v & (1 << self.sign_bit):
                return -(v & ((1 << self.sign_bit) - 1))
            return v
        if self.signed and v & (1 << (8 * self.size - 1)):
            return v - (1 << (8 * self.size))
        return v

    def check(self, value: int) -> str | None:
        """Why ``value`` may not be written here, or None."""
        lo, hi = self.bounds
        if not lo <= value <= hi:
            return f"{self.name} = {value} is outside [{lo}, {hi}]"
        return None

    @cached_property
    def bounds(self) -> tuple[int, int]:
        if self.minimum is not None or self.maximum is not None:
            lo = self.minimum if self.minimum is not None else self._natural[0]
            hi = self.maximum if self.maximum is not None else self._natural[1]
            return lo, hi
        return self._natural

    @property
    def _natural(self) -> tuple[int, int]:
        if self.sign_bit is not None:
            m = (1 << self.sign_bit) - 1
            return -m, m
        if self.signed:
            half = 1 << (8 * self.size - 1)
            return -half, half - 1
        return 0, (1 << (8 * self.size)) - 1


@dataclass(frozen=True)
class MotorModel:
    """A motor model: its control table and the unit conversions orca needs."""

    name: str
    family: Family
    model_number: int
    firmware: int
    registers: tuple[Register, ...]
    table_size: int
    #: baud register code -> bits per second
    baud_codes: dict[int, int]
    #: operating modes the model accepts (Dynamixel register 11 / Feetech register 33)
    modes: tuple[int, ...]
    #: mA per unit of the current registers; None = no current sensing/control (XC430-T240BB)
    current_unit_ma: float | None
    #: steps per revolution of the position registers
    steps_per_rev: int = 4096
    #: rad/s per unit of the velocity registers
    velocity_unit: float = 0.229 * 2 * math.pi / 60
    #: what the 2-byte word at the "current" address means: "current" (mA units) or "load" (0.1 % of max)
    load_kind: Literal["current", "load"] = "current"
    #: approximate current at 100 % PWM and stall (12 V), used to express an effort cap as a PWM limit on models
    #: without current control; an approximation (at stall, current grows roughly with PWM)
    stall_current_ma: float | None = None
    aliases: tuple[int, ...] = field(default_factory=tuple)

    @cached_property
    def by_name(self) -> dict[str, Register]:
        return {r.name: r for r in self.registers}

    @cached_property
    def by_address(self) -> dict[int, Register]:
        return {r.address: r for r in self.registers}

    def touching(self, start: int, end: int) -> list[Register]:
        """Registers overlapping bytes ``[start, end)`` (cached: writes to the same range repeat every tick)."""
        key = (start, end)
        cache = self._touching
        hit = cache.get(key)
        if hit is None:
            hit = cache[key] = [r for r in self.registers if r.address < end and r.address + r.size > start]
        return hit

    @cached_property
    def _touching(self) -> dict[tuple[int, int], list[Register]]:
        return {}

    def __getitem__(self, name: str) -> Register:
        try:
            return self.by_name[name]
        except KeyError:
            raise KeyError(f"{self.name} has no register '{name}'") from None

    def has(self, name: str) -> bool:
        return name in self.by_name

    @property
    def has_current_control(self) -> bool:
        return self.has("Goal_Current") or self.has("Goal_Torque")

    @property
    def rad_per_step(self) -> float:
        return 2 * math.pi / self.steps_per_rev

    def baud_code(self, baudrate: int) -> int:
        for code, rate in self.baud_codes.items():
            if rate == baudrate:
                return code
        raise UnsupportedBaudRate(
            f"{self.name} cannot run at {baudrate} baud: choose one of {', '.join(map(str, self.baud_codes.values()))}"
            " (--baudrate / sink.baudrate=)"
        )

    def defaults(self) -> bytearray:
        """The control table as it is after a factory reset."""
        mem = bytearray(self.table_size)
        for r in self.registers:
            mem[r.address : r.address + r.size] = r.encode(r.default)
        return mem


def _r(name: str, address: int, size: int, default: int = 0, **kw: object) -> Register:
    return Register(name, address, size, default, **kw)  # type: ignore[arg-type]


def _e(name: str, address: int, size: int, default: int = 0, **kw: object) -> Register:
    return Register(name, address, size, default, eeprom=True, **kw)  # type: ignore[arg-type]


def _ro(name: str, address: int, size: int, default: int = 0, **kw: object) -> Register:
    return Register(name, address, size, default, writable=False, **kw)  # type: ignore[arg-type]


# --- Dynamixel X series (Protocol 2.0) ------------------------------------------------------------------------

DXL_BAUDS = {0: 9600, 1: 57600, 2: 115200, 3: 1_000_000, 4: 2_000_000, 5: 3_000_000, 6: 4_000_000, 7: 4_500_000}

#: Dynamixel operating modes (register 11).
DXL_MODE_CURRENT = 0
DXL_MODE_VELOCITY = 1
DXL_MODE_POSITION = 3
DXL_MODE_EXTENDED_POSITION = 4
DXL_MODE_CURRENT_BASED_POSITION = 5
DXL_MODE_PWM = 16

#: Bus_Watchdog address (20 ms units; reads 0xFF after it stopped the motor, writing 0 clears it).
DXL_BUS_WATCHDOG = 98

#: Hardware_Error_Status (70) bits.
DXL_HW_VOLTAGE = 0x01
DXL_HW_OVERHEAT = 0x04
DXL_HW_ENCODER = 0x08
DXL_HW_SHOCK = 0x10
DXL_HW_OVERLOAD = 0x20


def _x_series(
    *,
    current_control: bool,
    temperature_limit: int,
    max_voltage: int,
    min_voltage: int,
    baud_max_code: int,
    indirect: int,
    indirect_data: int,
) -> tuple[Register, ...]:
    rows = [
        _ro("Model_Number", 0, 2, eeprom=True),
        _ro("Model_Information", 2, 4, eeprom=True),
        _ro("Firmware_Version", 6, 1, eeprom=True),
        _e("ID", 7, 1, 1, maximum=252),
        _e("Baud_Rate", 8, 1, 1, maximum=baud_max_code),
        _e("Return_Delay_Time", 9, 1, 250, maximum=254),
        _e("Drive_Mode", 10, 1, 0, maximum=13),
        _e("Operating_Mode", 11, 1, 3, maximum=16),
        _e("Secondary_ID", 12, 1, 255),
        _e("Protocol_Type", 13, 1, 2, minimum=1, maximum=2),
        _e("Homing_Offset", 20, 4, 0, signed=True, minimum=-1_044_479, maximum=1_044_479),
        _e("Moving_Threshold", 24, 4, 10, maximum=1023),
        _e("Temperature_Limit", 31, 1, temperature_limit, maximum=100),
        _e("Max_Voltage_Limit", 32, 2, max_voltage, minimum=min_voltage, maximum=max_voltage),
        _e("Min_Voltage_Limit", 34, 2, min_voltage, minimum=min_voltage, maximum=max_voltage),
        _e("PWM_Limit", 36, 2, 885, maximum=885),
    ]
    if current_control:
        rows.append(_e("Current_Limit", 38, 2, 910, maximum=910))
    rows += [
        _e("Velocity_Limit", 44, 4, 320, maximum=2047),
        _e("Max_Position_Limit", 48, 4, 4095, maximum=4095),
        _e("Min_Position_Limit", 52, 4, 0, maximum=4095),
        _e("Startup_Configuration", 60, 1, 0, maximum=3),
        _e("Shutdown", 63, 1, 0x34),
        _r("Torque_Enable", 64, 1, 0, maximum=1),
        _r("LED", 65, 1, 0, maximum=1),
        _r("Status_Return_Level", 68, 1, 2, maximum=2),
        _ro("Registered_Instruction", 69, 1),
        _ro("Hardware_Error_Status", 70, 1),
        _r("Velocity_I_Gain", 76, 2, 1600, maximum=16383),
        _r("Velocity_P_Gain", 78, 2, 180, maximum=16383),
        _r("Position_D_Gain", 80, 2, 0, maximum=16383),
        _r("Position_I_Gain", 82, 2, 0, maximum=16383),
        _r("Position_P_Gain", 84, 2, 400, maximum=16383),
        _r("Feedforward_2nd_Gain", 88, 2, 0, maximum=16383),
        _r("Feedforward_1st_Gain", 90, 2, 0, maximum=16383),
        _r("Bus_Watchdog", 98, 1, 0, maximum=127),
        _r("Goal_PWM", 100, 2, 885, signed=True, minimum=-885, maximum=885),
    ]
    if current_control:
        rows.append(_r("Goal_Current", 102, 2, 910, signed=True, minimum=-910, maximum=910))
    rows += [
        _r("Goal_Velocity", 104, 4, 0, signed=True, minimum=-2047, maximum=2047),
        _r("Profile_Acceleration", 108, 4, 0, maximum=32767),
        _r("Profile_Velocity", 112, 4, 0, maximum=32767),
        _r("Goal_Position", 116, 4, 0, signed=True, minimum=-1_048_575, maximum=1_048_575),
        _ro("Realtime_Tick", 120, 2),
        _ro("Moving", 122, 1),
        _ro("Moving_Status", 123, 1),
        _ro("Present_PWM", 124, 2, signed=True),
        _ro("Present_Current" if current_control else "Present_Load", 126, 2, signed=True),
        _ro("Present_Velocity", 128, 4, signed=True),
        _ro("Present_Position", 132, 4, signed=True),
        _ro("Velocity_Trajectory", 136, 4, signed=True),
        _ro("Position_Trajectory", 140, 4, signed=True),
        _ro("Present_Input_Voltage", 144, 2, 120),
        _ro("Present_Temperature", 146, 1, 25),
        _ro("Backup_Ready", 147, 1),
    ]
    # Indirect addressing: Indirect_Address_n (EEPROM) names any table byte; Indirect_Data_n reads it, so scattered
    # registers can be read as one contiguous block
    for n in range(1, indirect + 1):
        rows.append(_e(f"Indirect_Address_{n}", 168 + 2 * (n - 1), 2, indirect_data + n - 1, minimum=64,
                       maximum=indirect_data + indirect - 1))  # fmt: skip
    for n in range(1, indirect + 1):
        rows.append(_r(f"Indirect_Data_{n}", indirect_data + n - 1, 1))
    return tuple(rows)


XC330_T288 = MotorModel(
    name="XC330-T288",
    family="dynamixel",
    model_number=1220,
    firmware=52,
    registers=_x_series(
        current_control=True,
        temperature_limit=70,
        max_voltage=140,
        min_voltage=55,
        baud_max_code=6,
        indirect=20,
        indirect_data=208,
    ),  # Indirect_Address 168..207, Indirect_Data 208..227
    table_size=228,
    baud_codes={k: v for k, v in DXL_BAUDS.items() if k <= 6},
    modes=(0, 1, 3, 4, 5, 16),
    current_unit_ma=1.0,
)

XC430_T240BB = MotorModel(
    name="XC430-T240BB",
    family="dynamixel",
    model_number=1080,
    firmware=52,
    registers=_x_series(
        current_control=False,
        temperature_limit=80,
        max_voltage=160,
        min_voltage=60,
        baud_max_code=7,
        indirect=28,
        indirect_data=224,
    ),  # Indirect_Address 168..223, Indirect_Data 224..251
    table_size=252,
    baud_codes=dict(DXL_BAUDS),
    modes=(1, 3, 4, 16),
    current_unit_ma=None,
    load_kind="load",
    stall_current_ma=1400.0,  # XC430-W240 family datasheet, 12 V (unverified for the T240BB variant)
)

# --- Feetech STS/HLS ------------------------------------------------------------------------------------------

FEETECH_BAUDS = {0: 1_000_000, 1: 500_000, 2: 250_000, 3: 128_000, 4: 115_200, 5: 76_800, 6: 57_600, 7: 38_400}

#: Feetech operating modes (register 33).
FT_MODE_POSITION = 0
FT_MODE_WHEEL = 1
FT_MODE_PWM = 2
FT_MODE_STEP = 3

#: Feetech status ERR / Status (65) bits.
FT_ERR_VOLTAGE = 0x01
FT_ERR_ANGLE = 0x02
FT_ERR_OVERHEAT = 0x04
FT_ERR_OVERCURRENT = 0x08
FT_ERR_OVERLOAD = 0x20


def _hls(*, max_temp: int) -> tuple[Register, ...]:
    return (
        _ro("Firmware_Major_Version", 0, 1, 3, eeprom=True),
        _ro("Firmware_Minor_Version", 1, 1, 10, eeprom=True),
        _ro("Model_Number", 3, 2, eeprom=True),
        _e("ID", 5, 1, 1, maximum=253),
        _e("Baud_Rate", 6, 1, 0, maximum=7),
        _e("Return_Delay_Time", 7, 1, 250, maximum=254),
        _e("Response_Status_Level", 8, 1, 1, maximum=1),
        _e("Min_Position_Limit", 9, 2, 0, maximum=4095),
        _e("Max_Position_Limit", 11, 2, 4095, maximum=4095),
        _e("Max_Temperature_Limit", 13, 1, max_temp, maximum=100),
        _e("Max_Voltage_Limit", 14, 1, 140),
        _e("Min_Voltage_Limit", 15, 1, 40),
        _e("Max_Torque_Limit", 16, 2, 1000, maximum=1000),
        _e("Setting_Byte", 18, 1, 12),
        _e("Protection_Switch", 19, 1, 44),
        _e("LED_Alarm_Condition", 20, 1, 47),
        _e("P_Coefficient", 21, 1, 32),
        _e("D_Coefficient", 22, 1, 32),
        _e("I_Coefficient", 23, 1, 0),
        _e("Minimum_Startup_Force", 24, 2, 16, maximum=1000),
        _e("CW_Dead_Zone", 26, 1, 1),
        _e("CCW_Dead_Zone", 27, 1, 1),
        _e("Protection_Current", 28, 2, 500, maximum=2047),
        _e("Angular_Resolution", 30, 1, 1),
        _e("Homing_Offset", 31, 2, 0, sign_bit=11),
        _e("Operating_Mode", 33, 1, 0, maximum=3),
        _e("Protective_Torque", 34, 1, 20, maximum=100),
        _e("Protection_Time", 35, 1, 200),
        _e("Overload_Torque", 36, 1, 80, maximum=100),
        _r("Torque_Enable", 40, 1, 0, maximum=128),
        _r("Acceleration", 41, 1, 0),
        _r("Goal_Position", 42, 2, 0, sign_bit=15),
        _r("Goal_Torque", 44, 2, 0, maximum=2047),
        _r("Goal_Speed", 46, 2, 0, sign_bit=15),
        _r("Torque_Limit", 48, 2, 1000, maximum=1000),
        _r("Kp", 50, 1, 32, maximum=254),
        _r("Kd", 51, 1, 32, maximum=254),
        _r("Ki", 52, 1, 0, maximum=254),
        _r("Lock", 55, 1, 1, maximum=1),
        _ro("Present_Position", 56, 2, sign_bit=15),
        _ro("Present_Speed", 58, 2, sign_bit=15),
        _ro("Present_Load", 60, 2, sign_bit=10),
        _ro("Present_Voltage", 62, 1, 120),
        _ro("Present_Temperature", 63, 1, 25),
        _ro("Async_Write_Flag", 64, 1),
        _ro("Status", 65, 1),
        _ro("Moving", 66, 1),
        _ro("Present_Current", 69, 2, sign_bit=15),
    )


HLS3915 = MotorModel(
    name="HLS3915",
    family="feetech",
    model_number=6922,
    aliases=(5130,),
    firmware=3,
    registers=_hls(max_temp=70),
    table_size=86,
    baud_codes=dict(FEETECH_BAUDS),
    modes=(0, 1, 2, 3),
    current_unit_ma=6.5,
    velocity_unit=0.732 * 2 * math.pi / 60,
)

HLS3930 = MotorModel(
    name="HLS3930",
    family="feetech",
    model_number=4106,
    firmware=3,
    registers=_hls(max_temp=70),
    table_size=86,
    baud_codes=dict(FEETECH_BAUDS),
    modes=(0, 1, 2, 3),
    current_unit_ma=6.5,
    velocity_unit=0.732 * 2 * math.pi / 60,
)

MODELS: dict[str, MotorModel] = {m.name: m for m in (XC330_T288, XC430_T240BB, HLS3915, HLS3930)}


def motor_model(name: str) -> MotorModel:
    """The control table for a model name as written in ``conf/hand/*.yaml``."""
    try:
        return MODELS[name]
    except KeyError:
        raise KeyError(f"unknown motor model '{name}': orca knows {', '.join(MODELS)}") from None


def model_by_number(family: Family, number: int) -> MotorModel | None:
    """The model a PING reported, or None for a model orca does not know."""
    for m in MODELS.values():
        if m.family == family and (m.model_number == number or number in m.aliases):
            return m
    return None


def indirect_data_address(model: MotorModel) -> int | None:
    """Where Indirect_Data_1 sits (XC330: 208, XC430: 224), or None for models without indirect addressing."""
    return model["Indirect_Data_1"].address if model.has("Indirect_Data_1") else None


#: Dynamixel firmware versions from which FAST_SYNC_READ works (X330 v46+, X430 v45+).
FAST_SYNC_MIN_FIRMWARE = {"XC330-T288": 46, "XC430-T240BB": 45}
