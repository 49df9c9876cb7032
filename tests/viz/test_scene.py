import numpy as np

from orca.retarget.kinematics import load_kinematics
from orca.viz.scene import load_scene


def _compose(scene, frames, link):
    """root -> link from the per-joint frames, as a viewer composes them."""
    from scipy.spatial.transform import Rotation

    by_child = {f.child: f for f in frames}
    t = np.eye(4)
    for child in scene.link_path(link)[1:]:
        f = by_child[child]
        m = np.eye(4)
        m[:3, :3] = Rotation.from_quat(f.rotation).as_matrix()
        m[:3, 3] = f.translation
        t = t @ m
    return t


def test_joint_frames_compose_to_the_retargeters_forward_kinematics():
    scene = load_scene("right")
    kin = load_kinematics("right")
    rng = np.random.default_rng(0)
    q = rng.uniform(kin.lower, kin.upper)
    frames = scene.frames(q)
    assert {f.child for f in frames} == set(scene.links) - {scene.root}
    pts = kin.fk(q)
    palm = _compose(scene, frames, "palm")
    for name in ("index_tip", "thumb_tip", "pinky_tip"):
        tip = _compose(scene, frames, name)
        rel = np.linalg.inv(palm) @ tip
        assert np.allclose(rel[:3, 3], pts[kin.keypoint_names.index(name)], atol=1e-9)


def test_visual_poses_are_the_link_frames_times_the_visual_origins():
    scene = load_scene("right")
    q = np.linspace(-0.3, 0.9, 17)
    frames = scene.frames(q)
    poses = scene.visual_poses(q)
    for i in (0, len(scene.visuals) // 2, len(scene.visuals) - 1):
        v = scene.visuals[i]
        assert np.allclose(poses[i], _compose(scene, frames, v.link) @ v.origin, atol=1e-9)


def test_scene_has_every_links_visuals_and_rejects_bad_vectors():
    import pytest

    scene = load_scene("left")
    assert len(scene.visuals) > 50 and {v.kind for v in scene.visuals} == {"box", "cylinder", "sphere"}
    assert all(v.link in scene.links for v in scene.visuals)
    with pytest.raises(ValueError, match="17 entries"):
        scene.moving_frames(np.zeros(3))
