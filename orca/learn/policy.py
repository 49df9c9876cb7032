"""A trained LeRobot policy as an orca joint-space controller: Observation in, OrcaJointPositions out.

The policy class is never named here: lerobot's factory resolves it from the checkpoint's ``config.json``
(``type: act | diffusion | pi0 | smolvla | ...``), and the checkpoint's own pre/post-processor pipelines
(normalisation with the training set's statistics, device placement, tokenisation for language policies) wrap it,
exactly as ``lerobot-eval`` and ``lerobot-record --policy.path`` use it.  The observation contract comes from the
checkpoint's input features (and, when given, the training dataset's metadata), so the adapter refuses a sink whose
cameras or image sizes differ from what the policy was trained on instead of feeding it garbage.

>>> policy = LeRobotPolicyAdapter.from_pretrained("outputs/train/checkpoints/last/pretrained_model")
>>> joints = policy.select_action(observation, task="rotate the cube")
"""

from __future__ import annotations

import json
import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from orca.core.types import Image, Observation, OrcaJointPositions
from orca.errors import OrcaError
from orca.schema.contract import IMAGE_PREFIX, STATE_KEY, CameraSpec, ObservationContract

log = logging.getLogger(__name__)


def quiet_lerobot() -> None:
    """Silence lerobot's torchcodec probe (a page of tracebacks when system FFmpeg is absent; orca uses PyAV)."""
    logging.getLogger("lerobot.utils.import_utils").setLevel(logging.ERROR)


def resolve_device(device: str | None) -> str:
    if device and device != "auto":
        return device
    import torch

    return "cuda" if torch.cuda.is_available() else "cpu"


def checkpoint_dir(path: str | Path) -> Path:
    """The ``pretrained_model`` folder of a training run, a checkpoint, or the folder itself."""
    p = Path(path).expanduser()
    for cand in (p, p / "pretrained_model", p / "checkpoints" / "last" / "pretrained_model"):
        if (cand / "config.json").is_file():
            return cand
    if not p.exists():
        raise OrcaError(f"policy.path: {p} does not exist: give a training output dir or a pretrained_model folder")
    raise OrcaError(
        f"policy.path: {p} holds no lerobot checkpoint (config.json): give <train dir>, <train dir>/checkpoints/"
        "<step>, or its pretrained_model folder"
    )


class LeRobotPolicyAdapter:
    """Runs a lerobot ``PreTrainedPolicy`` (with its processors) on orca observations."""

    def __init__(
        self,
        policy: Any,
        preprocessor: Any,
        postprocessor: Any,
        contract: ObservationContract,
        *,
        device: str = "cpu",
        path: Path | None = None,
    ) -> None:
        self.policy = policy
        self.preprocessor = preprocessor
        self.postprocessor = postprocessor
        self.contract = contract
        self.device = device
        self.path = path
        self.calls = 0
        #: the newest image of each camera: a sink that renders slower than it ticks still feeds every call
        self._images: dict[str, Image] = {}

    @property
    def type(self) -> str:
        return str(self.policy.config.type)

    # --- loading -------------------------------------------------------------------------------------------
    @classmethod
    def from_pretrained(
        cls,
        path: str | Path,
        *,
        dataset_repo_id: str | None = None,
        dataset_root: str | Path | None = None,
        device: str | None = None,
        task: str | None = None,
    ) -> LeRobotPolicyAdapter:
        """Load a checkpoint; the policy class comes from its config through lerobot's factory.

        ``dataset_repo_id``/``dataset_root`` name the training dataset (for joint names, fps and the task text);
        by default the dataset recorded in the checkpoint's ``train_config.json`` is used when it is on disk.
        """
        ckpt = checkpoint_dir(path)  # before the heavy imports: a wrong path fails in milliseconds
        quiet_lerobot()
        from lerobot.configs.policies import PreTrainedConfig
        from lerobot.policies.factory import get_policy_class, make_pre_post_processors

        dev = resolve_device(device)
        try:
            cfg = PreTrainedConfig.from_pretrained(str(ckpt))
        except Exception as e:  # noqa: BLE001 - draccus/json errors on a broken config
            raise OrcaError(
                f"policy.path: cannot read {ckpt / 'config.json'} ({e}): is it a lerobot checkpoint?"
            ) from None
        cfg.device = dev
        cfg.pretrained_path = ckpt
        policy_cls = get_policy_class(cfg.type)
        policy = policy_cls.from_pretrained(str(ckpt), config=cfg)
        policy.eval()
        pre, post = make_pre_post_processors(
            cfg, pretrained_path=str(ckpt), preprocessor_overrides={"device_processor": {"device": dev}}
        )
        contract = _contract_of(cfg, ckpt, dataset_repo_id, dataset_root, task)
        log.info("loaded %s policy from %s on %s", cfg.type, ckpt, dev)
        return cls(policy, pre, post, contract, device=dev, path=ckpt)

    # --- acting --------------------------------------------------------------------------------------------
    def reset(self) -> None:
        """Forget the action queue / observation history (call at the start of every episode)."""
        self.policy.reset()
        self._images = {}
        for proc in (self.preprocessor, self.postprocessor):
            reset = getattr(proc, "reset", None)
            if callable(reset):
                reset()

    def select_action(
        self,
        observation: Observation,
        task: str | None = None,
        images: Mapping[str, Image] | None = None,
        model: object | None = None,
    ) -> OrcaJointPositions:
        """Joint targets for ``observation`` (images from the observation, or from ``images`` by camera)."""
        import torch
        from lerobot.policies.utils import prepare_observation_for_inference

        self._images.update(images or {})
        self._images.update(observation.images)
        raw = self.contract.policy_inputs(observation, self._images)
        text = task if task is not None else (observation.task or self.contract.task)
        with torch.inference_mode():
            batch = prepare_observation_for_inference(raw, torch.device(self.device), text, self.contract.robot_type)
            batch = self.preprocessor(batch)
            action = self.policy.select_action(batch)
            action = self.postprocessor(action)
        self.calls += 1
        return self.contract.joints_from_action(action.detach().to("cpu").numpy(), model=model)

    __call__ = select_action


def _contract_of(
    cfg: Any, ckpt: Path, repo_id: str | None, root: str | Path | None, task: str | None
) -> ObservationContract:
    """The contract the policy was trained with: its input features, plus the dataset's names/fps/task if known."""
    cams = []
    for key, ft in (cfg.input_features or {}).items():
        if key.startswith(IMAGE_PREFIX):
            _c, h, w = (int(x) for x in ft.shape)
            cams.append(CameraSpec(key[len(IMAGE_PREFIX) :], h, w))
    state = (cfg.input_features or {}).get(STATE_KEY)
    fps, text, names = 30, "", None
    if repo_id is None and root is None:
        repo_id, root = _dataset_from_train_config(ckpt)
    if root is not None or repo_id is not None:
        try:
            from lerobot.datasets.dataset_metadata import LeRobotDatasetMetadata

            meta = LeRobotDatasetMetadata(repo_id or "local/dataset", root=root)
            fps = int(meta.fps)
            names = list(meta.features.get(STATE_KEY, {}).get("names") or []) or None
            tasks = list(meta.tasks.index) if meta.tasks is not None else []
            text = tasks[0] if len(tasks) == 1 else ""
        except Exception as e:  # noqa: BLE001 - the dataset only refines the contract
            log.info("training dataset metadata not available (%s); using the checkpoint's features only", e)
    base = ObservationContract(fps=fps, task=task if task is not None else text, cameras=tuple(cams))
    if names is not None:
        base = ObservationContract(fps=fps, task=base.task, cameras=base.cameras, joint_names=tuple(names))
    if state is not None and int(state.shape[0]) != len(base.joint_names):
        raise OrcaError(
            f"the policy takes a {state.shape[0]}-d state but the Orcahand has {len(base.joint_names)} joints: "
            "it was trained on another robot's dataset"
        )
    return base


def _dataset_from_train_config(ckpt: Path) -> tuple[str | None, str | None]:
    f = ckpt / "train_config.json"
    if not f.is_file():
        return None, None
    try:
        d = json.loads(f.read_text()).get("dataset", {})
    except (OSError, ValueError):
        return None, None
    root = d.get("root")
    if root and not (Path(root) / "meta" / "info.json").is_file():
        return None, None
    return d.get("repo_id"), root
