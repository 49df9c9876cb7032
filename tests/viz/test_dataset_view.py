"""``orca view DATASET``: a LeRobot dataset (written by lerobot's API) logged to a .rrd, read back by Rerun's CLI."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from orca.core.joints import JOINT_NAMES
from orca.errors import OrcaError

pytest.importorskip("lerobot")
pytest.importorskip("rerun")
pytestmark = pytest.mark.slow  # lerobot (torch) import: ~20 s on a loaded 2-core machine


@pytest.fixture(scope="module")
def dataset(tmp_path_factory) -> Path:
    import logging

    logging.getLogger("lerobot.utils.import_utils").setLevel(logging.ERROR)
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from orca.schema.contract import CameraSpec, ObservationContract

    root = tmp_path_factory.mktemp("ds") / "orca-view"
    contract = ObservationContract(fps=10, task="hold", cameras=(CameraSpec("top", 16, 20),))
    ds = LeRobotDataset.create(repo_id="local/orca-view", fps=10, features=contract.features(video=False), root=root,
                               robot_type=contract.robot_type, use_videos=False)  # fmt: skip
    for e in range(2):
        for k in range(4):
            q = np.full(17, 0.05 * k + 0.1 * e, np.float32)
            ds.add_frame({"observation.state": q, "action": q + 0.01, "task": "hold",
                          "observation.images.top": np.full((16, 20, 3), 40 * k, np.uint8)})  # fmt: skip
        ds.save_episode()
    ds.finalize()
    return root


def _rrd_entities(path: Path) -> set[str]:
    import rerun_cli

    cli = Path(rerun_cli.__file__).parent / "rerun"
    out = subprocess.run([str(cli), "rrd", "print", str(path)], capture_output=True, text=True, timeout=60, check=True,
                         env={**os.environ, "RERUN_ANALYTICS": "false"}).stdout  # fmt: skip
    return {line.split(" - ")[1].strip() for line in out.splitlines() if line.startswith("Chunk(") and " - " in line}


def test_episodes_logged_with_hand_cameras_and_timelines(dataset, tmp_path):
    import rerun as rr

    from orca.viz.dataset import log_dataset, open_dataset

    ds = open_dataset(dataset)
    rrd = tmp_path / "view.rrd"
    rec = rr.RecordingStream("orca-dataset-test")
    rec.save(str(rrd))
    summary = log_dataset(ds, rec, [1])
    rec.flush()
    rec.disconnect()
    assert summary.frames == 4 and summary.episodes == [1] and summary.cameras == ["top"]
    ents = _rrd_entities(rrd)
    assert {"/hand/state/box", "/hand/target/sphere", "/cameras/top", "/joints/state", "/joints/target"} <= ents
    assert list(ds.meta.features["observation.state"]["names"]) == list(JOINT_NAMES)


def test_view_command_and_bad_inputs(dataset, tmp_path):
    from typer.testing import CliRunner

    from orca.cli import _load_plugins, app
    from orca.viz.dataset import log_dataset, open_dataset

    _load_plugins()
    rrd = tmp_path / "cli.rrd"
    r = CliRunner().invoke(app, ["view", str(dataset), "--save", str(rrd), "-e", "0"])
    assert r.exit_code == 0, r.output
    assert rrd.is_file() and "/cameras/top" in _rrd_entities(rrd)
    with pytest.raises(OrcaError, match="not a LeRobot dataset"):
        open_dataset(tmp_path)
    with pytest.raises(OrcaError, match="episodes 0..1"):
        import rerun as rr

        log_dataset(open_dataset(dataset), rr.RecordingStream("x"), [5])
