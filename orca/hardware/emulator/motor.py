"""One emulated motor: a control table in memory plus the tendon-driven joint behind it.

The physics is deliberately simple but has the features calibration, tensioning and the safety code depend on:

* the motor's position controller pushes with a current ``kp * error``, capped by the effort limit of the mode
  (Goal_Current / Current_Limit in current-based position, the PWM limit otherwise, Goal_Torque on HLS);
* between the hard stops the joint moves against friction and damping (velocity capped at the velocity limit);
  past a stop the tendon stretches like a stiff spring, so the motor stalls where spring force = effort cap,
  and Present_Current rises to the cap;
* with torque off the stretched tendon pulls the motor back onto the stop, so a torque-off reading *is* the stop;
* temperature rises with current squared and cools exponentially towards ambient; above the temperature limit the
  motor flags overheating and drops torque (Dynamixel Shutdown / Feetech protection), as real firmware does;
* sustained saturation at the hardware maximum raises an overload error (and it can be injected).

Positions are kept in an "actual" continuous frame (rad); each family maps it to its Present_Position frame
(Dynamixel: multi-turn, turn count lost at power-on/reboot; Feetech: single turn 0..4095 minus Homing_Offset).
"""

from __future__ import annotations

import math
import random
import struct
from dataclasses import dataclass

from orca.hardware import control_table as ct
from orca.hardware.control_table import MotorModel, Register

_DXL_PRESENT = struct.Struct("<hhii")  # Present_PWM 124, Present_Current/Load 126, Velocity 128, Position 132
_FT_POS = struct.Struct("<HHH")  # Present_Position 56, Present_Speed 58, Present_Load 60
_FT_U16 = struct.Struct("<H")  # Present_Current 69
_PRESENT_NAMES = (
    "Present_PWM",
    "Present_Current",
    "Present_Load",
    "Present_Velocity",
    "Present_Position",
    "Present_Speed",
    "Present_Temperature",
    "Moving",
)


#: Bus_Watchdog reads this (-1) after it stopped the motor; writing 0 clears it
WATCHDOG_ERROR = 0xFF
WATCHDOG_UNIT_S = 0.020


def _sm(v: int, bit: int) -> int:
    """int -> sign-magnitude."""
    return (-v) | (1 << bit) if v < 0 else v


@dataclass
class PhysicsParams:
    """Emulator tuning (not datasheet facts): picked so behaviour matches what orca_core documents."""

    stop_lo: float
    stop_hi: float
    #: tendon + stop stiffness seen at the motor (mA of holding current per rad of stretch)
    stiffness_ma_per_rad: float = 6000.0
    #: viscous load (mA per rad/s): sets how fast the motor follows (time constant damping/kp)
    damping: float = 60.0
    friction_ma: float = 12.0
    #: position controller gain at the default P gain (mA per rad of error)
    kp_ma_per_rad: float = 5000.0
    #: current at 100 % PWM (the hardware ceiling)
    hw_max_ma: float = 910.0
    no_load_speed: float = 7.7
    #: °C per (mA² s) of heating and the cooling time constant (s)
    heat_per_ma2_s: float = 4.0e-6
    cool_tau_s: float = 120.0
    ambient_c: float = 25.0
    #: seconds at the hardware current ceiling before an overload error
    overload_after_s: float = 2.0
    noise_ticks: int = 1


_NAMES = {
    "dynamixel": {
        "torque": "Torque_Enable", "goal": "Goal_Position", "present": "Present_Position",
        "velocity": "Present_Velocity", "temperature": "Present_Temperature", "moving": "Moving",
        "delay": "Return_Delay_Time", "srl": "Status_Return_Level", "mode": "Operating_Mode",
        "homing": "Homing_Offset", "temp_limit": "Temperature_Limit",
    },
    "feetech": {
        "torque": "Torque_Enable", "goal": "Goal_Position", "present": "Present_Position",
        "velocity": "Present_Speed", "temperature": "Present_Temperature", "moving": "Moving",
        "delay": "Return_Delay_Time", "srl": "Response_Status_Level", "mode": "Operating_Mode",
        "homing": "Homing_Offset", "temp_limit": "Max_Temperature_Limit",
    },
}  # fmt: skip


class EmulatedMotor:
    """Control table + physics of one motor.  Not thread-safe: the emulator holds its lock around every call."""

    def __init__(
        self,
        model: MotorModel,
        motor_id: int,
        physics: PhysicsParams,
        *,
        theta: float,
        baud_code: int,
        return_delay: int = 0,
        firmware: int | None = None,
        rng: random.Random | None = None,
    ) -> None:
        self.model = model
        self.family = model.family
        self.p = physics
        self.rng = rng or random.Random(motor_id)
        names = _NAMES[self.family]
        self.r: dict[str, Register] = {k: model[v] for k, v in names.items()}
        self.mem = model.defaults()
        self._cache: dict[str, int] = {}
        self._set("Model_Number", model.model_number)
        if self.family == "dynamixel":
            self._set("Firmware_Version", firmware if firmware is not None else model.firmware)
        else:
            self._set("Firmware_Major_Version", firmware if firmware is not None else model.firmware)
        self._set("ID", motor_id)
        self._set("Baud_Rate", baud_code)
        self._set(names["delay"], return_delay)
        self.saved_eeprom = bytes(self.mem)  # what survives a power cycle
        self.theta = theta
        self.omega = 0.0
        self.current_ma = 0.0
        self.temperature = physics.ambient_c
        self.powered = True
        self.offline_until = 0.0
        self.turn_base = 0
        self.saturated_s = 0.0
        self.pending: tuple[int, bytes] | None = None  # REG_WRITE
        self.peak_current_ma = 0.0
        #: wall-clock time of the last instruction packet this motor received (the bus watchdog counts from it)
        self.last_contact = 0.0
        #: when the bus watchdog last stopped this motor (None: never)
        self.watchdog_tripped_at: float | None = None
        self._dirty = True
        self._rebase()
        self._hold_goal()

    # --- control table access (decoded values cached: the emulator reads them on every packet) ----------
    def _set(self, name: str, value: int) -> None:
        reg = self.model.by_name[name]
        self.mem[reg.address : reg.address + reg.size] = reg.encode(value)
        self._cache[name] = int(value)

    def get(self, name: str) -> int:
        v = self._cache.get(name)
        if v is None:
            reg = self.model[name]
            v = self._cache[name] = reg.decode(self.mem[reg.address : reg.address + reg.size])
        return v

    def _getr(self, key: str) -> int:
        return self.get(self.r[key].name)

    def _load_mem(self, mem: bytearray) -> None:
        self.mem = mem
        self._cache = {}

    @property
    def id(self) -> int:
        return self.get("ID")

    @property
    def baudrate(self) -> int:
        return self.model.baud_codes.get(self.get("Baud_Rate"), -1)

    @property
    def return_delay_s(self) -> float:
        return self._getr("delay") * 2e-6

    @property
    def status_return_level(self) -> int:
        return self._getr("srl")

    @property
    def torque(self) -> bool:
        return self._getr("torque") != 0

    @property
    def mode(self) -> int:
        return self._getr("mode")

    @property
    def hw_error(self) -> int:
        if self.family == "dynamixel":
            return self.get("Hardware_Error_Status")
        return self.get("Status")

    def set_hw_error(self, bits: int) -> None:
        if self.family == "dynamixel":
            self._set("Hardware_Error_Status", self.hw_error | bits)
            if bits & self.get("Shutdown"):
                self._set("Torque_Enable", 0)
        else:
            self._set("Status", self.hw_error | bits)
            self._set("Torque_Enable", 0)

    def clear_hw_error(self) -> None:
        self._set("Hardware_Error_Status" if self.family == "dynamixel" else "Status", 0)

    # --- position frames -------------------------------------------------------------------------------
    @property
    def step(self) -> float:
        return self.model.rad_per_step

    def _ticks(self) -> int:
        return round(self.theta / self.step)

    def present_raw(self) -> int:
        homing = self._getr("homing")
        if self.family == "dynamixel":
            return self._ticks() + homing - self.turn_base
        return (self._ticks() - homing) % self.model.steps_per_rev

    def frame_offset_rad(self) -> float:
        """actual = reported + offset, in radians (for tests comparing against the emulator's stops)."""
        homing = self._getr("homing")
        if self.family == "dynamixel":
            return (self.turn_base - homing) * self.step
        # single-turn: the turn the stops lie in is ambiguous; report the frame of the current position
        raw = self.present_raw()
        return (self._ticks() - raw) * self.step

    def _rebase(self) -> None:
        """Forget the turn count (power-on, reboot, entering single-turn position mode)."""
        if self.family == "dynamixel":
            homing = self._getr("homing")
            self.turn_base = math.floor((self._ticks() + homing) / self.model.steps_per_rev) * self.model.steps_per_rev

    def _hold_goal(self) -> None:
        self._set("Goal_Position", self.present_raw())

    # --- the bus watchdog (Dynamixel X, Bus_Watchdog 98 in 20 ms units) ---------------------------------
    @property
    def watchdog_tripped(self) -> bool:
        return self.family == "dynamixel" and self.get("Bus_Watchdog") == WATCHDOG_ERROR

    def check_watchdog(self, now: float) -> bool:
        """Stop (goal = where the motor is, goal writes refused) when torque is on, the watchdog is armed and no
        packet came for longer than it allows: what the firmware does when the host goes silent."""
        if self.family != "dynamixel" or not self.powered or not self.torque:
            return False
        units = self.get("Bus_Watchdog")
        if not 0 < units <= 127 or now - self.last_contact <= units * WATCHDOG_UNIT_S:
            return False
        self._hold_goal()
        self._set("Bus_Watchdog", WATCHDOG_ERROR)
        self.watchdog_tripped_at = now
        return True

    def target_theta(self) -> float:
        goal = self._getr("goal")
        if self.family == "dynamixel":
            return (goal - self._getr("homing") + self.turn_base) * self.step
        # single-turn: the servo drives by the difference in its own 0..4095 frame, never across the wrap
        return self.theta + (goal - self.present_raw()) * self.step

    def effort_cap_ma(self) -> float:
        hw = self.p.hw_max_ma
        if self.family == "dynamixel":
            pwm = min(self.get("PWM_Limit"), abs(self.get("Goal_PWM"))) / 885.0
            cap = hw * pwm
            if self.mode in (ct.DXL_MODE_CURRENT_BASED_POSITION, ct.DXL_MODE_CURRENT) and self.model.has(
                "Goal_Current"
            ):
                unit = self.model.current_unit_ma or 1.0
                cap = min(cap, abs(self.get("Goal_Current")) * unit, self.get("Current_Limit") * unit)
            return cap
        cap = hw * min(self.get("Torque_Limit"), self.get("Max_Torque_Limit")) / 1000.0
        goal_torque = self.get("Goal_Torque")
        if goal_torque > 0:
            cap = min(cap, goal_torque * (self.model.current_unit_ma or 6.5))
        return cap

    def speed_cap(self) -> float:
        v = self.p.no_load_speed
        if self.family == "dynamixel":
            v = min(v, self.get("Velocity_Limit") * self.model.velocity_unit)
            prof = self.get("Profile_Velocity")
            if prof > 0:
                v = min(v, prof * self.model.velocity_unit)
        else:
            sp = abs(self.get("Goal_Speed"))
            if sp > 0:
                v = min(v, sp * self.model.velocity_unit)
        return v

    # --- physics ---------------------------------------------------------------------------------------
    def _spring(self, theta: float) -> float:
        p = self.p
        if theta > p.stop_hi:
            return p.stiffness_ma_per_rad * (theta - p.stop_hi)
        if theta < p.stop_lo:
            return p.stiffness_ma_per_rad * (theta - p.stop_lo)
        return 0.0

    def advance(self, dt: float) -> None:
        """Integrate ``dt`` seconds of motion and heat."""
        if dt <= 0 or not self.powered:
            return
        self._dirty = True
        p = self.p
        torque = self.torque
        i_cmd = 0.0
        if not torque and p.stop_lo <= self.theta <= p.stop_hi:
            # released and between the stops: nothing moves, the motor only cools
            self.omega = 0.0
            self.current_ma = 0.0
            self.temperature = p.ambient_c + (self.temperature - p.ambient_c) * math.exp(-dt / p.cool_tau_s)
            self._thermal_checks(False)
            return
        if torque:
            mode = self.mode
            cap = self.effort_cap_ma()
            vmax = self.speed_cap()
            position_mode = self.family == "feetech" or mode in (3, 4, 5)
            target = self.target_theta() if position_mode else 0.0
        n = max(1, min(400, math.ceil(dt / 0.002)))
        i2 = 0.0  # ∫ i² dt over the sub-steps: what heats the motor
        h = dt / n
        for _ in range(n):
            th = self.theta
            spring = self._spring(th)
            if torque:
                if position_mode:
                    i_cmd = p.kp_ma_per_rad * (target - th)
                elif self.family == "dynamixel" and mode == ct.DXL_MODE_CURRENT and self.model.has("Goal_Current"):
                    i_cmd = self.get("Goal_Current") * (self.model.current_unit_ma or 1.0)
                elif self.family == "dynamixel" and mode == ct.DXL_MODE_VELOCITY:
                    i_cmd = 40.0 * (self.get("Goal_Velocity") * self.model.velocity_unit - self.omega) * 10
                else:  # PWM
                    i_cmd = self.get("Goal_PWM") / 885.0 * p.hw_max_ma
                i_cmd = cap if i_cmd > cap else (-cap if i_cmd < -cap else i_cmd)
                i2 += i_cmd * i_cmd * h
                net = i_cmd - spring
                if spring == 0.0 and abs(net) <= p.friction_ma:
                    om = 0.0
                else:
                    om = (net - math.copysign(p.friction_ma, net)) / p.damping if spring == 0.0 else net / p.damping
                om = vmax if om > vmax else (-vmax if om < -vmax else om)
            else:
                # back-driven: a stretched tendon pulls the motor onto its stop; between the stops it stays
                om = -spring / p.damping * 2.0
                lim = 3 * p.no_load_speed
                om = lim if om > lim else (-lim if om < -lim else om)
            nxt = th + om * h
            # never jump across a stop in one sub-step when released
            if not torque and spring != 0.0 and (self._spring(nxt) * spring < 0):
                nxt = p.stop_hi if spring > 0 else p.stop_lo
            self.theta = nxt
            self.omega = om
        self.current_ma = i_cmd if torque else 0.0
        self.peak_current_ma = max(self.peak_current_ma, abs(self.current_ma))
        # heat
        decay = math.exp(-dt / p.cool_tau_s)
        self.temperature = p.ambient_c + (self.temperature - p.ambient_c) * decay + p.heat_per_ma2_s * i2
        self._thermal_checks(torque, dt)

    def _thermal_checks(self, torque: bool, dt: float = 0.0) -> None:
        p = self.p
        limit = self._getr("temp_limit")
        overheat_bit = ct.DXL_HW_OVERHEAT if self.family == "dynamixel" else ct.FT_ERR_OVERHEAT
        if self.temperature > limit:
            self.set_hw_error(overheat_bit)
        elif self.family == "feetech" and self.hw_error & overheat_bit and self.temperature < limit - 5:
            self._set("Status", self.hw_error & ~overheat_bit)  # Feetech clears its overheat flag once cool
        # overload: saturated at the hardware ceiling for too long
        if torque and abs(self.current_ma) >= 0.98 * p.hw_max_ma:
            self.saturated_s += dt
            if self.saturated_s > p.overload_after_s:
                self.set_hw_error(ct.DXL_HW_OVERLOAD if self.family == "dynamixel" else ct.FT_ERR_OVERLOAD)
        else:
            self.saturated_s = 0.0

    def refresh_present(self) -> None:
        """Write the physics state into the Present_* registers (one struct pack: this runs for every read)."""
        noise = self.rng.randint(-self.p.noise_ticks, self.p.noise_ticks) if self.p.noise_ticks else 0
        raw = self.present_raw() + noise
        temp = max(0, min(255, round(self.temperature)))
        moving = 1 if abs(self.omega) > 0.02 else 0
        vel = round(self.omega / self.model.velocity_unit)
        cache = self._cache
        mem = self.mem
        if self.family == "dynamixel":
            if self.model.current_unit_ma:
                word = round(self.current_ma / self.model.current_unit_ma)
                word = max(-910, min(910, word))
            else:
                word = max(-1000, min(1000, round(self.current_ma / self.p.hw_max_ma * 1000)))
            pwm = round(max(-885, min(885, self.current_ma / self.p.hw_max_ma * 885)))
            vel = max(-2047, min(2047, vel))
            _DXL_PRESENT.pack_into(mem, 124, pwm, word, vel, raw)
            mem[146] = temp
            mem[122] = moving
        else:
            raw %= self.model.steps_per_rev
            unit = self.model.current_unit_ma or 6.5
            cur = max(-32767, min(32767, round(self.current_ma / unit)))
            load = max(-1023, min(1023, round(self.current_ma / self.p.hw_max_ma * 1000)))
            vel = max(-32767, min(32767, vel))
            _FT_POS.pack_into(mem, 56, raw, _sm(vel, 15), _sm(load, 10))
            mem[63] = temp
            mem[66] = moving
            _FT_U16.pack_into(mem, 69, _sm(cur, 15))
        for name in _PRESENT_NAMES:
            cache.pop(name, None)

    # --- lifecycle events ------------------------------------------------------------------------------
    def power_cycle(self) -> None:
        """Power loss and return: RAM back to defaults, EEPROM as last saved, turn count lost."""
        mem = bytearray(self.saved_eeprom)
        ram = self.model.defaults()
        for reg in self.model.registers:
            if not reg.eeprom:
                mem[reg.address : reg.address + reg.size] = ram[reg.address : reg.address + reg.size]
        self._load_mem(mem)
        self.current_ma = 0.0
        self.omega = 0.0
        self.saturated_s = 0.0
        self.pending = None
        self._dirty = True
        self._rebase()
        self._hold_goal()

    def reboot(self) -> None:
        """The REBOOT instruction: like a power cycle, but EEPROM keeps its current contents."""
        self.saved_eeprom = bytes(self.mem)
        self.power_cycle()

    def offset_calibrate(self, target: int) -> None:
        """Feetech OFSCAL (0x0B): set Homing_Offset so the present position reads ``target`` here; saved to
        EEPROM whatever the Lock says (as the firmware does: the new frame survives power-off)."""
        n = self.model.steps_per_rev
        offset = ((self._ticks() - int(target) + n // 2) % n) - n // 2
        offset = max(-2047, min(2047, offset))
        self._set("Homing_Offset", offset)
        reg = self.model.by_name["Homing_Offset"]
        saved = bytearray(self.saved_eeprom)
        saved[reg.address : reg.address + reg.size] = self.mem[reg.address : reg.address + reg.size]
        self.saved_eeprom = bytes(saved)
        self._dirty = True
        if not self.torque:
            self._hold_goal()

    def factory_reset(self, option: int) -> None:
        keep_id, keep_baud = self.id, self.get("Baud_Rate")
        self._load_mem(self.model.defaults())
        self._set("Model_Number", self.model.model_number)
        if self.family == "dynamixel":
            self._set("Firmware_Version", self.model.firmware)
        if option in (0x01, 0x02):
            self._set("ID", keep_id)
        if option == 0x02:
            self._set("Baud_Rate", keep_baud)
        self.saved_eeprom = bytes(self.mem)
        self._rebase()
        self._hold_goal()

    # --- writes from the bus ---------------------------------------------------------------------------
    def write(self, address: int, data: bytes) -> int:
        """Apply a write; returns 0 or a Protocol 2.0 error number (the Feetech side ignores the number)."""
        end = address + len(data)
        if address < 0 or end > self.model.table_size or not data:
            return 5  # data length
        touched = self.model.touching(address, end)
        for reg in touched:
            if reg.address < address or reg.address + reg.size > end:
                return 5  # partial register
            if not reg.writable:
                return 7  # access
            if reg.name.startswith("Goal_") and self.family == "dynamixel" and self.watchdog_tripped:
                return 7  # the bus watchdog stopped the motor: goals are refused until Bus_Watchdog is cleared
            if reg.eeprom and self.family == "dynamixel" and self.torque:
                return 7  # EEPROM locked while torque is on
            value = reg.decode(data[reg.address - address : reg.address - address + reg.size])
            why = reg.check(value)
            if why is not None:
                return 4  # data range
            if self.family == "dynamixel" and reg.name == "Goal_Position" and self.mode == ct.DXL_MODE_POSITION:
                if not self.get("Min_Position_Limit") <= value <= self.get("Max_Position_Limit"):
                    return 6  # data limit
            if reg.name == "Operating_Mode" and value not in self.model.modes:
                return 4
            if reg.name == "Torque_Enable" and value and self.hw_error:
                if self.family == "dynamixel" and self.hw_error & self.get("Shutdown"):
                    return 1  # result fail: reboot first
                if self.family == "feetech" and self.hw_error & ct.FT_ERR_OVERHEAT:
                    return 1
        base = self._indirect_base
        if base is not None and any(r.name.startswith("Indirect_Data_") for r in touched):
            for a in range(address, end):  # indirect data writes go through to the byte they name
                if base <= a < base + self._indirect_n:
                    src = self.get(f"Indirect_Address_{a - base + 1}")
                    if 64 <= src < len(self.mem):
                        self.mem[src] = data[a - address]
                        self._cache.clear()
        before_mode = self.mode
        torque_before = self.torque
        self.mem[address:end] = data
        names = {r.name for r in touched}
        for name in names:
            self._cache.pop(name, None)
        if "Torque_Enable" in names and self.family == "feetech":
            v = self.get("Torque_Enable")
            if v == 128:  # STS: make the present position read 2048 (the "middle")
                offset = self._ticks() - 2048
                offset = ((offset + 2048) % 4096) - 2048
                self._set("Homing_Offset", max(-2047, min(2047, offset)))
                self._set("Torque_Enable", 1 if torque_before else 0)
            elif v and self.hw_error & (ct.FT_ERR_OVERLOAD | ct.FT_ERR_OVERCURRENT):
                self._set("Status", self.hw_error & ~(ct.FT_ERR_OVERLOAD | ct.FT_ERR_OVERCURRENT))
        if "Operating_Mode" in names and self.mode != before_mode:
            if self.family == "dynamixel" and self.mode == ct.DXL_MODE_POSITION:
                self._rebase()
            self._hold_goal()
        if "Homing_Offset" in names and not self.torque:
            self._hold_goal()  # the reported frame shifted with the offset; keep the goal where the motor is
        # persistence: Dynamixel EEPROM always persists; Feetech only while Lock = 0
        if any(r.eeprom for r in touched):
            if self.family == "dynamixel" or self.get("Lock") == 0:
                saved = bytearray(self.saved_eeprom)
                for reg in touched:
                    if reg.eeprom:
                        saved[reg.address : reg.address + reg.size] = self.mem[reg.address : reg.address + reg.size]
                self.saved_eeprom = bytes(saved)
        return 0

    def read(self, address: int, length: int) -> bytes | None:
        if address < 0 or length <= 0 or address + length > self.model.table_size:
            return None
        if self._dirty:
            self._dirty = False
            self.refresh_present()
        out = bytes(self.mem[address : address + length])
        base = self._indirect_base
        if base is not None and address + length > base and address < base + self._indirect_n:
            buf = bytearray(out)
            for a in range(max(address, base), min(address + length, base + self._indirect_n)):
                src = self.get(f"Indirect_Address_{a - base + 1}")
                buf[a - address] = self.mem[src] if 0 <= src < len(self.mem) else 0
            out = bytes(buf)
        return out

    @property
    def _indirect_base(self) -> int | None:
        return self.model["Indirect_Data_1"].address if self.model.has("Indirect_Data_1") else None

    @property
    def _indirect_n(self) -> int:
        return sum(1 for r in self.model.registers if r.name.startswith("Indirect_Data_"))
