"""The hand's motors as one unit: SI units, one state read per tick, goal writes, torque, modes and effort caps.

Family and model differences stop here.  Above this layer everything is radians, rad/s, mA and °C in the chain's
order (canonical joint order for a hand).

**Position frames.**  Motors forget their turn count at power-on and reboot (Dynamixel) or only count one turn
(Feetech, 0..4095).  The chain keeps a continuous "host frame" per motor, ``host = raw + 2π·turn``: the turn is
tracked from read to read (a jump of more than π between two reads is a wrap, never motion: no finger motor moves
π between reads at loop rates), and anchored to a window (the calibrated limits) when one is known, so the same
physical position maps to the same number across sessions.  Goals go back through the same frame.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import numpy as np

from orca.core.motor_state import MotorState  # re-exported: the state of one read lives in the core layer
from orca.errors import OrcaError
from orca.hardware import control_table as ct
from orca.hardware.bus import Bus, SyncResult
from orca.hardware.control_table import MotorModel
from orca.hardware.protocol import dynamixel as dxlp
from orca.hardware.protocol import feetech as ftp

TWO_PI = 2 * math.pi
WATCHDOG_UNIT_S = 0.020  # Dynamixel Bus_Watchdog unit

# What a working motor can report (beyond it a reading is a read error, never a state):
#: temperatures (°C): Dynamixel's Temperature_Limit tops out at 100 °C, Feetech's protection well below
TEMP_RANGE_C = (0.0, 110.0)
#: between two reads less than 0.5 s apart: a temperature moves at most this much (°C) ...
TEMP_JUMP_C = 10.0
#: ... and a position at most this much plus MAX_SPEED_RAD_S * dt (rad; finger motors turn ~11 rad/s unloaded,
#: the emulator's sped-up physics up to 4x that)
POS_JUMP_RAD = 0.5
MAX_SPEED_RAD_S = 60.0
#: a jump seen on this many reads in a row is real (a re-based frame, a motor that really heats that fast)
CONFIRM_READS = 3

#: Mode names orca uses -> (Dynamixel mode with current control, without it, Feetech mode).
MODES: dict[str, tuple[int, int, int]] = {
    "current_based_position": (ct.DXL_MODE_CURRENT_BASED_POSITION, ct.DXL_MODE_EXTENDED_POSITION, ct.FT_MODE_POSITION),
    # "position" is multi-turn extended position on Dynamixel: single-turn mode 3 re-bases the position into one
    # turn and a goal from the continuous frame can then drive the long way round through a hard stop (#87).
    "position": (ct.DXL_MODE_EXTENDED_POSITION, ct.DXL_MODE_EXTENDED_POSITION, ct.FT_MODE_POSITION),
    "current": (ct.DXL_MODE_CURRENT, -1, -1),
    "velocity": (ct.DXL_MODE_VELOCITY, ct.DXL_MODE_VELOCITY, ct.FT_MODE_WHEEL),
}


class MotorsMissingError(OrcaError):
    """Some motors do not answer."""


class MotorChain:
    """A fixed list of motor ids on one bus, read and commanded together."""

    def __init__(self, bus: Bus, ids: Sequence[int], models: Sequence[MotorModel], *, fast_read: bool = True,
                 watchdog_s: float = 0.0) -> None:  # fmt: skip
        if len(ids) != len(models):
            raise ValueError("one motor model per id")
        fams = {m.family for m in models}
        if fams != {bus.family}:
            raise ValueError(f"a {bus.family} bus cannot drive {', '.join(sorted(fams))} motors")
        self.bus = bus
        self.family = bus.family
        self.ids = list(ids)
        self.models = list(models)
        self.index = {i: k for k, i in enumerate(self.ids)}
        self.n = len(self.ids)
        self.fast_read = fast_read and self.family == "dynamixel"
        self._step = np.array([m.rad_per_step for m in self.models])
        self._turn = np.zeros(self.n, dtype=np.int64)
        self._last_raw = np.full(self.n, np.nan)
        self._last_t = np.full(self.n, -np.inf)
        self._window: dict[int, tuple[float, float]] = {}
        n = self.n
        self._last = MotorState(
            0.0, np.full(n, np.nan), np.zeros(n), np.full(n, np.nan), np.zeros(n), np.full(n, np.nan),
            np.full(n, np.nan), np.zeros(n, dtype=np.int64), np.zeros(n, dtype=bool), np.full(n, np.inf),
        )  # fmt: skip
        self.goal_clamps = 0
        self._block = (126, 21) if self.family == "dynamixel" else (56, 15)
        #: Dynamixel indirect block in use: FAST_BULK_READ of (id, Indirect_Data_1, 7) per motor
        self._indirect_items: list[tuple[int, int, int]] | None = None
        self._indirect_failures = 0
        self._ids_arr = np.array(self.ids, dtype=np.uint8)
        self._win = np.full((self.n, 2), np.nan)
        self._cur_unit = np.array([m.current_unit_ma if m.current_unit_ma else np.nan for m in self.models])
        self._is_load = np.array([m.load_kind == "load" for m in self.models])
        self._vel_unit = np.array([m.velocity_unit for m in self.models])
        self._effort_cap_ma = np.full(self.n, np.nan)
        #: the motors' own bus watchdog (Dynamixel Bus_Watchdog, 20 ms units): with torque on, a motor that hears
        #: nothing for this long stops where it is, so a killed host (kill -9, a pulled cable) cannot leave the
        #: hand driving.  0 = off; the Feetech control tables here have no such register.
        self.watchdog_units = (min(127, max(1, math.ceil(watchdog_s / WATCHDOG_UNIT_S)))
                               if watchdog_s > 0 and self.family == "dynamixel" else 0)  # fmt: skip
        self._watchdog_armed = False
        #: readings refused as impossible (out of range or jumping faster than physics allows)
        self.implausible = 0
        ext = 256 * 4096  # Dynamixel extended position: ±256 turns
        self._tick_lo = np.array([-ext if m.family == "dynamixel" else 0 for m in self.models], dtype=np.float64)
        self._tick_hi = np.array([ext if m.family == "dynamixel" else m.steps_per_rev - 1 for m in self.models],
                                 dtype=np.float64)  # fmt: skip
        self._cand = np.full((self.n, 2), np.nan)  # a jumped-to (position rad, temperature) waiting for confirmation
        self._votes = np.zeros(self.n, dtype=np.int64)
        #: the split-phase state read on the wire (see begin_exchange)
        self._pending_read: tuple[str, int, SyncResult | None] | None = None

    # --- discovery -------------------------------------------------------------------------------------
    def ping_all(self, retries: int = 1) -> dict[int, tuple[int, int] | None]:
        return {i: self.bus.ping(i, retries=retries) for i in self.ids}

    def check(self, retries: int = 1) -> list[str]:
        """Problems with the chain: missing motors, unexpected models (empty when all is well)."""
        ends = [self.ids[0], self.ids[-1]]
        if all(self.bus.ping(i, retries=retries) is None for i in ends):
            return [f"no motor answers (pinged ids {ends[0]} and {ends[1]}): check the power and the baud rate"]
        found = self.ping_all(retries)
        problems = []
        missing = [i for i, r in found.items() if r is None]
        if missing:
            problems.append(f"motors {', '.join(map(str, missing))} do not answer")
        for i, r in found.items():
            if r is None:
                continue
            model = self.models[self.index[i]]
            if r[0] != model.model_number and r[0] not in model.aliases:
                known = ct.model_by_number(self.family, r[0])  # type: ignore[arg-type]
                problems.append(
                    f"motor {i} is a {known.name if known else f'model {r[0]}'}, the hand model expects {model.name}"
                )
        return problems

    # --- frames ----------------------------------------------------------------------------------------
    def set_window(self, motor_id: int, lo: float, hi: float) -> None:
        """Anchor ``motor_id``'s host frame so its positions fall in (or nearest to) ``[lo, hi]`` rad."""
        self._window[motor_id] = (lo, hi)
        k = self.index[motor_id]
        self._win[k] = (lo, hi)
        if not np.isnan(self._last_raw[k]):
            self._turn[k] = self._anchor(self._last_raw[k], lo, hi)

    def clear_window(self, motor_id: int) -> None:
        self._window.pop(motor_id, None)
        self._win[self.index[motor_id]] = np.nan

    def raw_ticks(self, motor_id: int, host_rad: float) -> int:
        """A host-frame position as the motor's own Present/Goal_Position ticks."""
        k = self.index[motor_id]
        return round((host_rad - TWO_PI * float(self._turn[k])) / self._step[k])

    def reset_frame(self, motor_id: int) -> None:
        """Forget the frame of ``motor_id`` (its Homing_Offset changed): the next read starts it afresh."""
        k = self.index[motor_id]
        self._last_raw[k] = np.nan
        self._turn[k] = 0
        self.clear_window(motor_id)

    @staticmethod
    def _anchor(raw: float, lo: float, hi: float) -> int:
        mid = 0.5 * (lo + hi)
        return int(round((mid - raw) / TWO_PI))

    def _unwrap(self, k: int, raw: float, t: float) -> float:
        last = self._last_raw[k]
        if np.isnan(last) or (t - self._last_t[k] > 0.5 and self.ids[k] in self._window):
            w = self._window.get(self.ids[k])
            if w is not None:
                self._turn[k] = self._anchor(raw, *w)
        else:
            d = raw - last
            if abs(d) > math.pi:  # a wrap or a re-based frame (reboot), never motion
                self._turn[k] -= int(round(d / TWO_PI))
        self._last_raw[k] = raw
        self._last_t[k] = t
        return raw + TWO_PI * float(self._turn[k])

    # --- state -----------------------------------------------------------------------------------------
    @property
    def last(self) -> MotorState:
        return self._last

    def read_state(self, ids: Sequence[int] | None = None, *, prefix: bytes = b"") -> MotorState:
        """One sync read of position, velocity, current/load, voltage and temperature (``ids`` default all).

        ``prefix``: reply-less packets to send in the same write (see :meth:`exchange`).
        """
        if self.exchange_in_flight:  # the split-phase read in flight is older: decode it first, in order
            self.finish_exchange()
        if ids is None:
            return self._finish_read(self._send_read(prefix, split=False))
        addr, length = self._block
        want = list(ids)
        if self.fast_read:
            res = self.bus.fast_sync_read(want, addr, length, prefix=prefix)
        else:
            res = self.bus.sync_read(want, addr, length, prefix=prefix)
        return self._decode(res, time.perf_counter())

    def _send_read(self, prefix: bytes, *, split: bool) -> tuple[str, int, SyncResult | None]:
        """Put the state read of every motor (after ``prefix``) on the wire, the indirect block where mapped:
        (kind, the corrupt count before it, the result: None while it is in flight)."""
        corrupt = self.bus.stats.corrupt
        res = None
        if self._indirect_items is not None:
            kind, items = "indirect", self._indirect_items
            if split:
                self.bus.begin_fast_bulk_read(items, prefix=prefix)  # type: ignore[attr-defined]
            else:
                res = self.bus.fast_bulk_read(items, prefix=prefix)  # type: ignore[attr-defined]
        else:
            kind = "block"
            addr, length = self._block
            if split:
                (self.bus.begin_fast_sync_read if self.fast_read else self.bus.begin_sync_read)(
                    self.ids, addr, length, prefix=prefix
                )
            else:
                read = self.bus.fast_sync_read if self.fast_read else self.bus.sync_read
                res = read(self.ids, addr, length, prefix=prefix)
        return kind, corrupt, res

    def _finish_read(self, sent: tuple[str, int, SyncResult | None]) -> MotorState:
        """Decode the read :meth:`_send_read` sent, collecting it first if it is in flight (a failed indirect read
        falls back to the direct block, read at once)."""
        kind, corrupt, res = sent
        if res is None:
            res = self.bus.finish()
        t = time.perf_counter()
        if kind == "indirect":
            if res.raw is not None:
                state = self._decode_indirect(res.raw, t)
                if state is not None:
                    self._indirect_failures = 0
                    return state
            if not res.data and self.bus.stats.corrupt == corrupt:  # silence, not noise: unsupported?
                self._indirect_failures += 1
                if self._indirect_failures >= 3:
                    self._indirect_items = None  # never answered (old firmware): the direct block from now on
            self.bus.stats.retries += 1  # the direct block below is this read's retry (the goals went out already)
            addr, length = self._block
            read = self.bus.fast_sync_read if self.fast_read else self.bus.sync_read
            res = read(self.ids, addr, length)
            t = time.perf_counter()
        if res.raw is not None and self.family == "dynamixel":
            state = self._decode_fast(res.raw, t)
            if state is not None:
                return state
        return self._decode(res, t)

    def exchange(self, goals_rad: np.ndarray | None) -> MotorState:
        """The per-tick transaction: goals (SYNC_WRITE) and the state read go out in one write."""
        prefix = self.goal_packet(goals_rad) if goals_rad is not None else b""
        return self.read_state(prefix=prefix)

    # --- split phase: the tick's wire time overlaps the rest of the pipeline ---------------------------
    def begin_exchange(self, goals_rad: np.ndarray | None) -> None:
        """Send the goals (SYNC_WRITE) and the state read of every motor in one write and return at once;
        :meth:`finish_exchange` collects the reply (validated and retried exactly as :meth:`exchange` does).
        Any other transaction in between collects that reply first, so it stays this read's."""
        if self.exchange_in_flight:
            self.finish_exchange()
        prefix = self.goal_packet(goals_rad) if goals_rad is not None else b""
        self._pending_read = self._send_read(prefix, split=True)

    @property
    def exchange_in_flight(self) -> bool:
        return self._pending_read is not None

    def finish_exchange(self) -> MotorState:
        """The state read :meth:`begin_exchange` sent."""
        sent, self._pending_read = self._pending_read, None
        if sent is None:
            raise RuntimeError("MotorChain.finish_exchange() without begin_exchange()")
        return self._finish_read(sent)

    def _unwrap_many(self, idx: np.ndarray, raw: np.ndarray, t: float) -> np.ndarray:
        last = self._last_raw[idx]
        stale_gap = (t - self._last_t[idx] > 0.5) & ~np.isnan(self._win[idx, 0])
        anchor = np.isnan(last) | stale_gap
        d = raw - last
        jump = ~anchor & (np.abs(d) > math.pi)  # a wrap or a re-based frame (reboot), never motion
        if jump.any():
            self._turn[idx[jump]] -= np.rint(d[jump] / TWO_PI).astype(np.int64)
        for j in np.flatnonzero(anchor):
            k = idx[j]
            lo, hi = self._win[k]
            if not np.isnan(lo):
                self._turn[k] = self._anchor(raw[j], lo, hi)
        self._last_raw[idx] = raw
        self._last_t[idx] = t
        return raw + TWO_PI * self._turn[idx]

    def _plausible(self, idx: np.ndarray, ticks: np.ndarray, temp: np.ndarray, t: float) -> np.ndarray:
        """Which of these readings a working motor can give: in range, and no faster change than physics
        allows since the last accepted one (unless the same jump is seen CONFIRM_READS times in a row).
        The refused ones are counted in :attr:`implausible`; callers keep the motor's previous values."""
        ticks = np.asarray(ticks, dtype=np.float64)
        temp = np.asarray(temp, dtype=np.float64)
        ok = (temp >= TEMP_RANGE_C[0]) & (temp <= TEMP_RANGE_C[1])
        ok &= (ticks >= self._tick_lo[idx]) & (ticks <= self._tick_hi[idx])
        raw = ticks * self._step[idx]
        last = self._last_raw[idx]
        dt = t - self._last_t[idx]
        recent = ~np.isnan(last) & (dt < 0.5)
        if recent.any():
            d = raw - last
            d = np.abs(d - TWO_PI * np.rint(d / TWO_PI))  # whole turns are wraps and re-based frames, not motion
            last_temp = self._last.temperature_c[idx]
            with np.errstate(invalid="ignore"):
                jump = recent & ok & ((d > POS_JUMP_RAD + MAX_SPEED_RAD_S * dt)
                                      | (np.abs(temp - last_temp) > TEMP_JUMP_C))  # fmt: skip
            for j in np.flatnonzero(jump):
                k = idx[j]
                cand = self._cand[k]
                dp = raw[j] - cand[0]
                same = (abs(dp - TWO_PI * round(dp / TWO_PI)) <= POS_JUMP_RAD and abs(temp[j] - cand[1]) <= 3.0
                        if not np.isnan(cand[0]) else False)  # fmt: skip
                self._votes[k] = self._votes[k] + 1 if same else 1
                self._cand[k] = (raw[j], temp[j])
                if self._votes[k] >= CONFIRM_READS:
                    jump[j] = False  # the same new value again and again: real
            ok &= ~jump
            self._votes[idx[ok]] = 0
            self._cand[idx[ok]] = np.nan
        bad = int(ok.size - np.count_nonzero(ok))
        if bad:
            self.implausible += bad
        return ok

    def _merge(
        self,
        ok: np.ndarray,
        t: float,
        pos: np.ndarray,
        vel: np.ndarray,
        cur: np.ndarray,
        load: np.ndarray,
        temp: np.ndarray,
        volt: np.ndarray,
        err: np.ndarray,
    ) -> MotorState:
        """A state from a read in which only the ``ok`` motors' values count (the others keep their last)."""
        prev = self._last
        if ok.all():
            state = MotorState(t, pos, vel, cur, load, temp, volt, err, np.ones(self.n, dtype=bool),
                               np.zeros(self.n))  # fmt: skip
        else:
            ages = np.where(ok, 0.0, prev.age_s + (t - prev.t if prev.t else np.inf))
            state = MotorState(
                t, np.where(ok, pos, prev.position), np.where(ok, vel, prev.velocity),
                np.where(ok, cur, prev.current_ma), np.where(ok, load, prev.load),
                np.where(ok, temp, prev.temperature_c), np.where(ok, volt, prev.voltage_v),
                np.where(ok, err, prev.error), ok.copy(), ages,
            )  # fmt: skip
        self._last = state
        return state

    # --- the indirect block (Dynamixel): current/load, position and temperature in 7 bytes per motor -------
    def probe_indirect(self) -> bool:
        """Use the indirect block if every motor already maps it (read-only: an EEPROM check)."""
        if self.family != "dynamixel" or any(ct.indirect_data_address(m) is None for m in self.models):
            return False
        res = self.bus.sync_read(self.ids, 168, 2 * len(INDIRECT_SOURCES))
        want = b"".join(a.to_bytes(2, "little") for a in INDIRECT_SOURCES)
        if len(res.data) == self.n and all(d == want for d in res.data.values()):
            self._indirect_items = [(i, ct.indirect_data_address(m), len(INDIRECT_SOURCES))  # type: ignore[misc]
                                    for i, m in zip(self.ids, self.models, strict=True)]  # fmt: skip
            self._indirect_failures = 0
            return True
        self._indirect_items = None
        return False

    def ensure_indirect(self) -> bool:
        """Map the indirect block where it is not yet (torque must be off: EEPROM; written only when different)."""
        if self.family != "dynamixel" or self.probe_indirect():
            return self._indirect_items is not None
        if any(ct.indirect_data_address(m) is None for m in self.models):
            return False
        data = b"".join(a.to_bytes(2, "little") for a in INDIRECT_SOURCES)
        self.bus.sync_write(168, len(data), {i: data for i in self.ids})
        return self.probe_indirect()

    @property
    def uses_indirect(self) -> bool:
        return self._indirect_items is not None

    def _decode_indirect(self, raw: bytes, t: float) -> MotorState | None:
        arr = np.frombuffer(raw + b"\0\0", dtype=_DXL_INDIRECT, count=self.n)
        if not np.array_equal(arr["id"], self._ids_arr):
            return None
        prev = self._last
        idx = np.arange(self.n)
        temp = arr["temp"].astype(np.float64)
        ok = self._plausible(idx, arr["pos"], temp, t)
        pos = prev.position.copy()
        pos[ok] = self._unwrap_many(idx[ok], arr["pos"][ok] * self._step[ok], t)
        dt = t - prev.t
        vel = (pos - prev.position) / dt if 0 < dt < 0.5 else np.zeros(self.n)
        vel = np.where(np.isnan(vel), 0.0, vel)  # velocity from successive positions (not in the 7-byte block)
        word = arr["cur"].astype(np.float64)
        cur = np.where(self._is_load, np.nan, word * self._cur_unit)
        cap = self._effort_cap_ma
        with np.errstate(invalid="ignore", divide="ignore"):
            load = np.where(self._is_load, word / 1000.0, np.where(np.isnan(cap) | (cap == 0), 0.0, cur / cap))
        alert = (arr["err"] & 0x80).astype(np.int64)
        err = np.where(alert != 0, np.where(prev.error != 0, prev.error, 0x80), 0)
        return self._merge(ok, t, pos, vel, cur, load, temp, prev.voltage_v.copy(), err)

    def _decode_fast(self, raw: bytes, t: float) -> MotorState | None:
        """Vectorised decode of a complete FAST_SYNC_READ of the 21-byte block from every motor."""
        arr = np.frombuffer(raw + b"\0\0", dtype=_DXL_FAST, count=self.n)
        if not np.array_equal(arr["id"], self._ids_arr):
            return None
        idx = np.arange(self.n)
        temp = arr["temp"].astype(np.float64)
        ok = self._plausible(idx, arr["pos"], temp, t)
        pos = self._last.position.copy()
        pos[ok] = self._unwrap_many(idx[ok], arr["pos"][ok] * self._step[ok], t)
        word = arr["cur"].astype(np.float64)
        cur = np.where(self._is_load, np.nan, word * self._cur_unit)
        cap = self._effort_cap_ma
        with np.errstate(invalid="ignore", divide="ignore"):
            load = np.where(self._is_load, word / 1000.0, np.where(np.isnan(cap) | (cap == 0), 0.0, cur / cap))
        prev = self._last.error
        alert = (arr["err"] & 0x80).astype(np.int64)
        err = np.where(alert != 0, np.where(prev != 0, prev, 0x80), 0)
        return self._merge(ok, t, pos, arr["vel"] * self._vel_unit, cur, load, temp, arr["volt"] * 0.1, err)

    def _decode(self, res: SyncResult, t: float) -> MotorState:
        prev = self._last
        pos, vel, cur, load = prev.position.copy(), prev.velocity.copy(), prev.current_ma.copy(), prev.load.copy()
        temp, volt, err = prev.temperature_c.copy(), prev.voltage_v.copy(), prev.error.copy()
        fresh = np.zeros(self.n, dtype=bool)
        dxl = self.family == "dynamixel"
        for i, data in res.data.items():
            k = self.index.get(i)
            if k is None:
                continue
            if dxl:
                word = int.from_bytes(data[0:2], "little", signed=True)
                v = int.from_bytes(data[2:6], "little", signed=True)
                p = int.from_bytes(data[6:10], "little", signed=True)
                volt[k] = (data[18] | (data[19] << 8)) * 0.1
                temp[k] = data[20]
                e = res.errors.get(i, 0) & 0x80
                err[k] = err[k] if (e and err[k]) else (0x80 if e else 0)
                lword = 0
            else:
                p = _sm(data[0] | (data[1] << 8), 15)
                v = _sm(data[2] | (data[3] << 8), 15)
                lword = _sm(data[4] | (data[5] << 8), 10)
                volt[k] = data[6] * 0.1
                temp[k] = data[7]
                err[k] = data[9] | res.errors.get(i, 0)
                word = _sm(data[13] | (data[14] << 8), 15)
            kk = np.array([k])
            if not self._plausible(kk, np.array([p]), np.array([float(data[20] if dxl else data[7])]), t)[0]:
                temp[k], volt[k], err[k] = prev.temperature_c[k], prev.voltage_v[k], prev.error[k]
                continue  # a read error: this motor keeps its last values and ages
            pos[k] = self._unwrap(k, p * self._step[k], t)
            vel[k] = v * self._vel_unit[k]
            if self._is_load[k]:
                load[k] = word / 1000.0
                cur[k] = np.nan
            else:
                cur[k] = word * self._cur_unit[k]
                cap = self._effort_cap_ma[k]
                load[k] = cur[k] / cap if cap and not np.isnan(cap) else (lword / 1000.0 if not dxl else 0.0)
            fresh[k] = True
        ages = np.where(fresh, 0.0, prev.age_s + (t - prev.t if prev.t else np.inf))
        state = MotorState(t, pos, vel, cur, load, temp, volt, err, fresh, ages)
        self._last = state
        return state

    def read_hardware_errors(self, ids: Sequence[int]) -> dict[int, int]:
        """Dynamixel Hardware_Error_Status (70) / Feetech Status (65) for ``ids`` (motors that answered)."""
        addr = 70 if self.family == "dynamixel" else 65
        res = self.bus.sync_read(list(ids), addr, 1)
        out = {i: d[0] for i, d in res.data.items()}
        for i, e in out.items():
            k = self.index[i]
            arr = self._last.error
            arr[k] = e
        return out

    # --- commands --------------------------------------------------------------------------------------
    @property
    def watchdog_s(self) -> float:
        """How long the motors wait after the host's last packet before they stop on their own (0 = never)."""
        return self.watchdog_units * WATCHDOG_UNIT_S

    def _watchdog_packets(self, value: int) -> bytes:
        data = b"".join(bytes((i, value)) for i in self.ids)
        return dxlp.instruction(dxlp.BROADCAST_ID, dxlp.SYNC_WRITE, dxlp.u16(ct.DXL_BUS_WATCHDOG) + dxlp.u16(1) + data)

    def arm_watchdog(self) -> None:
        """Arm the bus watchdog on every motor (a RAM register: allowed with torque on; reply-less)."""
        if self.watchdog_units:
            self.bus.quiet_after_s = 0.5 * self.watchdog_s
            self.bus.send(self._watchdog_packets(0) + self._watchdog_packets(self.watchdog_units))
            self.bus.quiet_seen = False
            self._watchdog_armed = True

    def _rearm_prefix(self) -> bytes:
        """After a pause long enough for the watchdog to have stopped the motors (an operator prompt, a slow
        step), clear and re-arm it ahead of the next goals: a stopped motor refuses goals until cleared."""
        if not self._watchdog_armed:
            return b""
        if not self.bus.quiet_seen and time.perf_counter() - self.bus.last_write < self.bus.quiet_after_s:
            return b""
        self.bus.quiet_seen = False
        return self._watchdog_packets(0) + self._watchdog_packets(self.watchdog_units)

    def goal_packet(self, host_rad: np.ndarray, mask: np.ndarray | None = None) -> bytes:
        """The SYNC_WRITE of goal positions (host frame, rad) for every motor (or the ``mask``ed ones), after a
        watchdog re-arm when the bus was quiet for a while."""
        return self._rearm_prefix() + self._goal_packet(host_rad, mask)

    def _goal_packet(self, host_rad: np.ndarray, mask: np.ndarray | None = None) -> bytes:
        ticks = np.rint((np.asarray(host_rad, dtype=np.float64) - TWO_PI * self._turn) / self._step).astype(np.int64)
        sel = slice(None) if mask is None else np.asarray(mask, dtype=bool)
        if self.family == "feetech":
            clamped = np.clip(ticks, 0, 4095)  # single turn: never a goal across the wrap
            self.goal_clamps += int(np.count_nonzero(clamped != ticks))
            rec = np.empty(self.n, dtype=_FT_GOAL)
            rec["id"], rec["goal"] = self._ids_arr, clamped
            params = bytes((42, 2)) + rec[sel].tobytes()
            return ftp.instruction(ftp.BROADCAST_ID, ftp.SYNC_WRITE, params)
        rec = np.empty(self.n, dtype=_DXL_GOAL)
        rec["id"], rec["goal"] = self._ids_arr, ticks
        params = b"\x74\x00\x04\x00" + rec[sel].tobytes()  # Goal_Position: address 116, 4 bytes
        return dxlp.instruction(dxlp.BROADCAST_ID, dxlp.SYNC_WRITE, params)

    def write_goal_positions(self, host_rad: np.ndarray, mask: np.ndarray | None = None) -> None:
        """Goal positions (host frame, rad) for every motor (or the ``mask``ed ones) in one SYNC_WRITE."""
        if mask is not None and not np.any(mask):
            return
        self.bus.send(self.goal_packet(host_rad, mask))

    def _register_write(self, name: str, values: dict[int, int], *, ack: bool = False) -> list[int]:
        """Write ``name`` on several motors; returns ids that did not acknowledge (``ack``) or lack the register."""
        failed = []
        if name.startswith("Goal_"):
            rearm = self._rearm_prefix()  # a watchdog-stopped motor refuses every goal register
            if rearm:
                self.bus.send(rearm)
        groups: dict[tuple[int, int], dict[int, bytes]] = {}
        for i, v in values.items():
            model = self.models[self.index[i]]
            if not model.has(name):
                failed.append(i)
                continue
            reg = model[name]
            if ack:
                if not self.bus.write(i, reg.address, reg.encode(v)):
                    failed.append(i)
            else:
                groups.setdefault((reg.address, reg.size), {})[i] = reg.encode(v)
        for (addr, size), data in groups.items():
            self.bus.sync_write(addr, size, data)
        return failed

    def write_register(self, name: str, value: int | dict[int, int], ids: Sequence[int] | None = None,
                       *, ack: bool = True) -> list[int]:  # fmt: skip
        ids = self.ids if ids is None else list(ids)
        values = value if isinstance(value, dict) else {i: int(value) for i in ids}
        return self._register_write(name, values, ack=ack)

    def read_register(self, name: str, ids: Sequence[int] | None = None) -> dict[int, int]:
        """``name`` from each motor that has it and answers (one sync read per address/size)."""
        ids = self.ids if ids is None else list(ids)
        groups: dict[tuple[int, int], list[int]] = {}
        regs = {}
        for i in ids:
            model = self.models[self.index[i]]
            if model.has(name):
                reg = model[name]
                regs[i] = reg
                groups.setdefault((reg.address, reg.size), []).append(i)
        out = {}
        for (addr, size), group in groups.items():
            res = self.bus.sync_read(group, addr, size)
            for i, d in res.data.items():
                out[i] = regs[i].decode(d)
        return out

    def set_torque(self, enabled: bool, ids: Sequence[int] | None = None, attempts: int = 3) -> list[int]:
        """Torque on/off with acknowledgement (re-sent to motors whose ack got lost); returns the ids that never
        confirmed."""
        todo = self.ids if ids is None else list(ids)
        if enabled:
            self.arm_watchdog()  # first: the acknowledged torque writes below then follow it on the wire
        for _ in range(max(1, attempts)):
            todo = self.write_register("Torque_Enable", 1 if enabled else 0, todo, ack=True)
            if not todo:
                break
        return todo

    def torque_enabled(self, ids: Sequence[int] | None = None) -> dict[int, bool]:
        return {i: bool(v) for i, v in self.read_register("Torque_Enable", ids).items()}

    def mode_value(self, k: int, mode: str) -> int:
        try:
            with_current, without, feetech = MODES[mode]
        except KeyError:
            raise ValueError(f"unknown control mode '{mode}': choose one of {', '.join(MODES)}") from None
        model = self.models[k]
        if self.family == "feetech":
            value = feetech
        else:
            value = with_current if model.has_current_control else without
        if value < 0 or value not in model.modes:
            raise ValueError(f"{model.name} (motor {self.ids[k]}) has no '{mode}' mode")
        return value

    def set_mode(self, mode: str, ids: Sequence[int] | None = None) -> list[int]:
        """Operating mode by orca name (torque must be off: it is an EEPROM register). Unchanged modes are skipped."""
        ids = self.ids if ids is None else list(ids)
        wanted = {i: self.mode_value(self.index[i], mode) for i in ids}
        current = self.read_register("Operating_Mode", ids)
        change = {i: v for i, v in wanted.items() if current.get(i) != v}
        return self._register_write("Operating_Mode", change, ack=True) if change else []

    def set_effort_limit(self, current_ma: float | Sequence[float], ids: Sequence[int] | None = None) -> list[int]:
        """Cap each motor's effort at ``current_ma``: Goal_Current (XC330), Goal_Torque (HLS), Goal_PWM (XC430)."""
        ids = self.ids if ids is None else list(ids)
        arr = np.asarray(current_ma, dtype=float)
        vals = [float(arr)] * len(ids) if arr.ndim == 0 else [float(c) for c in arr]
        by_name: dict[str, dict[int, int]] = {}
        for i, ma in zip(ids, vals, strict=True):
            k = self.index[i]
            model = self.models[k]
            if model.has("Goal_Current"):
                limit = model["Goal_Current"].bounds[1]
                by_name.setdefault("Goal_Current", {})[i] = int(min(limit, max(0, round(ma / model.current_unit_ma))))  # type: ignore[operator]
            elif model.has("Goal_Torque"):
                by_name.setdefault("Goal_Torque", {})[i] = int(min(2047, max(1, round(ma / model.current_unit_ma))))  # type: ignore[operator]
            elif model.stall_current_ma:
                pwm = int(min(885, max(1, round(ma / model.stall_current_ma * 885))))
                by_name.setdefault("Goal_PWM", {})[i] = pwm
            self._effort_cap_ma[k] = ma
        failed = []
        for name, values in by_name.items():
            failed += self._register_write(name, values, ack=True)
        return failed

    def reboot(self, motor_id: int, timeout_s: float = 2.0) -> bool:
        """REBOOT (Dynamixel) and wait until the motor answers again; False if it did not come back."""
        if not self.bus.reboot(motor_id):
            return False
        time.sleep(0.05)
        deadline = time.perf_counter() + timeout_s
        while time.perf_counter() < deadline:
            if self.bus.ping(motor_id, retries=0) is not None:
                return True  # the motor re-based its frame; the next read's unwrap absorbs the jump
            time.sleep(0.02)
        return False


_DXL_FAST = np.dtype([("err", "u1"), ("id", "u1"), ("cur", "<i2"), ("vel", "<i4"), ("pos", "<i4"), ("vt", "<i4"),
                      ("pt", "<i4"), ("volt", "<u2"), ("temp", "u1"), ("crc", "<u2")])  # fmt: skip
_DXL_GOAL = np.dtype([("id", "u1"), ("goal", "<i4")])
#: the bytes the indirect block maps, in order: Present_Current/Load (126-127), Present_Position (132-135),
#: Present_Temperature (146)
INDIRECT_SOURCES = (126, 127, 132, 133, 134, 135, 146)
_DXL_INDIRECT = np.dtype([("err", "u1"), ("id", "u1"), ("cur", "<i2"), ("pos", "<i4"), ("temp", "u1"), ("crc", "<u2")])
_FT_GOAL = np.dtype([("id", "u1"), ("goal", "<u2")])


def _sm(v: int, bit: int) -> int:
    """Sign-magnitude to int."""
    return -(v & ((1 << bit) - 1)) if v & (1 << bit) else v
