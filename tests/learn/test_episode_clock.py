"""``sink.episode_clock=true``: an episode's physics depends on its seed alone, not on the ticks run before it."""

from __future__ import annotations

import numpy as np
import pytest

from orca.config import compose, load_hand, to_dict
from orca.learn.tasks import episode_resetter
from orca.pipeline import make_component
from orca.pipeline.component import Inputs, RunContext
from orca.pipeline.timing import SimClock

FPS = 30  # 16.67 physics steps of 2 ms per tick: which ticks get 17 follows the tick count


def _episode(episode_clock: bool, ticks_before: int, seed: int = 5, ticks: int = 12) -> np.ndarray:
    cfg = compose(["task=cube", "sink=sim", f"sink.episode_clock={str(episode_clock).lower()}"])
    ctx = RunContext(hand=load_hand(cfg), rate_hz=FPS, task=to_dict(cfg.task), clock=SimClock(), deterministic=True)
    sink = make_component("sink", to_dict(cfg.sink), ctx)
    sink.start()
    try:
        k = 0
        for _ in range(ticks_before):  # an earlier episode's worth of ticks in the same process
            sink.step(Inputs({}, {}), k / FPS)
            k += 1
        episode_resetter(sink)(seed, k / FPS)
        states = []
        for _ in range(ticks):
            states.append(np.asarray(sink.step(Inputs({}, {}), k / FPS)["observation"].extras["cube_pose"]))
            k += 1
        return np.stack(states)
    finally:
        sink.stop()


def test_with_the_episode_clock_an_episode_is_the_same_after_any_number_of_ticks():
    first = _episode(True, ticks_before=1)
    for before in (2, 3, 8):  # every phase of the 3-tick (50-step) cycle
        np.testing.assert_array_equal(_episode(True, ticks_before=before), first)


def test_without_it_the_ticks_before_shift_the_physics_grid():
    """Why sharded runs turn it on: the default (kept for the #12 datasets) lets the earlier ticks matter."""
    with pytest.raises(AssertionError):
        np.testing.assert_array_equal(_episode(False, ticks_before=2), _episode(False, ticks_before=1))
