"""The Tactile stream type: validated where it is made, NaN only as 'no sensor', codecs and the dataset contract."""

from __future__ import annotations

import numpy as np
import pytest

from orca.core.types import TACTILE_NAMES, Observation, OrcaJointPositions, Tactile


def test_tactile_validates_shape_absence_and_sign():
    t = Tactile.from_dict({"thumb": [0.1, -0.2, 3.0], "ring": [0, 0, 0.5]}, time=1.0, seq=4)
    assert t.present.tolist() == [True, False, False, True, False]
    assert t.normal[0] == 3.0 and np.isnan(t.normal[1])
    assert t.as_vector().shape == (15,) and t.as_vector()[1] == np.float32(-0.2) and t.as_vector()[3] == 0.0
    assert TACTILE_NAMES[:3] == ("thumb.fx", "thumb.fy", "thumb.fz") and len(TACTILE_NAMES) == 15
    with pytest.raises(ValueError, match=r"\(5, 3\)"):
        Tactile(np.zeros((4, 3)))
    half = np.zeros((5, 3))
    half[2, 0] = np.nan
    with pytest.raises(ValueError, match="middle hold NaN"):
        Tactile(half)
    neg = np.zeros((5, 3))
    neg[4, 2] = -1.0
    with pytest.raises(ValueError, match="pinky is negative"):
        Tactile(neg)
    with pytest.raises(ValueError, match="unknown finger 'palm'"):
        Tactile.from_dict({"palm": [0, 0, 1]})
    with pytest.raises(ValueError, match=r"taxels\['index'\]"):
        Tactile(np.zeros((5, 3)), taxels={"index": np.zeros((3, 2))})
    with pytest.raises(ValueError, match="read-only"):
        t.forces[0, 0] = 1.0


def test_observation_carries_tactile_and_the_codecs_round_trip_it():
    from orca.schema.codec import codec_for

    t = Tactile.from_dict({"index": [0.5, 0.0, 2.0]}, saturated=frozenset({"index"}), seq=9, source="tactile")
    obs = Observation(state=OrcaJointPositions.from_dict({"index_mcp": 0.2}), tactile=t)
    with pytest.raises(ValueError, match="Observation.tactile"):
        Observation(state=obs.state, tactile=np.zeros((5, 3)))  # type: ignore[arg-type]
    back = codec_for(t).decode_bytes(codec_for(t).encode_bytes(t, 1.0))
    assert np.array_equal(back.forces, t.forces, equal_nan=True) and back.saturated == {"index"} and back.seq == 9
    o2 = codec_for(obs).decode_bytes(codec_for(obs).encode_bytes(obs, 1.0))
    assert np.array_equal(o2.tactile.forces, t.forces, equal_nan=True)
    assert codec_for(Observation(state=obs.state)).encode(Observation(state=obs.state), 0.0)["tactile"] is None


def test_the_dataset_contract_declares_and_fills_observation_tactile():
    from orca.errors import OrcaError
    from orca.schema.contract import TACTILE_KEY, ObservationContract

    c = ObservationContract.from_task({"fps": 30, "tactile": True})
    feats = c.features()
    assert feats[TACTILE_KEY] == {"dtype": "float32", "shape": (15,), "names": list(TACTILE_NAMES)}
    assert TACTILE_KEY not in ObservationContract.from_task({"fps": 30}).features()
    assert ObservationContract.from_features(feats, fps=30).tactile
    state = OrcaJointPositions.from_array(np.zeros(17))
    t = Tactile.from_dict({"middle": [0, 0, 4.0]})
    frame = c.frame(Observation(state=state, tactile=t), None)
    assert frame[TACTILE_KEY].dtype == np.float32 and frame[TACTILE_KEY][8] == 4.0
    assert c.policy_inputs(Observation(state=state, tactile=t))[TACTILE_KEY][8] == 4.0
    with pytest.raises(OrcaError, match="sink provides no fingertip forces"):
        c.frame(Observation(state=state), None)
    with pytest.raises(OrcaError, match="trained with fingertip forces"):
        ObservationContract.from_task({"fps": 30}).check_compatible(c)
