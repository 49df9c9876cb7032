"""MediaPipe on the real human-hand video: found in ≥ 95 % of frames, and the landmarks agree with the reference.

To fit the test budget the video source processes one frame in three (207 of the 621 frames); the tracker still
sees the file's own timestamps.  The reference landmarks (tests/data/human_hand_right_landmarks.npz) are
MediaPipe world landmarks in another project's operator frame: both sides are put in orca's wrist frame
(orca.core.frames) before comparing.
"""

from __future__ import annotations

import numpy as np
import pytest

from orca.core.frames import to_wrist_frame
from orca.sources.video import VideoSource
from orca.sources.webcam import WebcamSource

from .helpers import check_hand_frame

EVERY_NTH = 3


@pytest.fixture(scope="module")
def video_run(video_path, model_path, hand_model):
    from orca.pipeline.component import RunContext

    src = VideoSource(VideoSource.Config(path=str(video_path), realtime=False, every_nth=EVERY_NTH),
                      RunContext(hand=hand_model))  # fmt: skip
    src.start()
    frames: dict[int, object] = {}
    processed = 0
    while not src.finished():
        out = src.read()
        if src.frame_index >= processed * EVERY_NTH:
            processed = src.frame_index // EVERY_NTH + 1
        if out:
            frames[src.frame_index] = out["hand"]
    stats = src.stats()
    src.stop()
    return frames, processed, stats


def test_hand_found_in_95_percent_of_frames(video_run):
    frames, processed, stats = video_run
    assert processed == 207 == stats["frames"]
    assert len(frames) >= 0.95 * processed
    assert stats["published"] == len(frames)


def test_every_frame_is_a_right_hand_in_the_wrist_frame(video_run):
    frames, _, _ = video_run
    for f in frames.values():
        check_hand_frame(f, handedness="right", source="video", wrist_pose=False)


def test_landmarks_agree_with_the_reference_after_the_frame_transform(video_run, human_hand_data):
    frames, _, _ = video_run
    ref = np.load(human_hand_data / "human_hand_right_landmarks.npz")["landmarks"]
    assert ref.shape == (621, 21, 3)
    err = np.stack([np.linalg.norm(f.landmarks - to_wrist_frame(ref[i])[0], axis=1) for i, f in frames.items()])
    assert np.median(err) < 0.002  # 2 mm
    assert np.percentile(err, 95) < 0.01
    # and the reference's own frame is a fixed relabelling of ours: x = palm normal, y = thumb side, z = fingers
    lm = ref[0]
    r = to_wrist_frame(lm)[1]  # columns: our x, y, z axes in the reference frame
    np.testing.assert_allclose(np.abs(r[:, 1]) @ [0, 0, 1], 1.0, atol=0.01)  # our +y ≈ its +z


def test_mirrored_input_reports_the_other_hand_unless_swapped(video_path, model_path):
    import cv2

    from orca.teleop.landmarks import hand_frame
    from orca.teleop.mediapipe_hands import HandTracker

    cap = cv2.VideoCapture(str(video_path))
    imgs = [cap.read()[1] for _ in range(15)]
    cap.release()
    for swap, expect in ((False, "left"), (True, "right")):
        tracker = HandTracker(model_path, swap_handedness=swap)
        try:
            dets = [tracker.detect(cv2.flip(img, 1)[:, :, ::-1], i / 30) for i, img in enumerate(imgs)]
        finally:
            tracker.close()
        found = [d[0] for d in dets if d]
        assert len(found) >= 14 and {d.handedness for d in found} == {expect}
        if not swap:  # mirrored pixels give mirrored geometry: a proper left hand in orca's convention
            f = hand_frame(found[0].world, "left", source="t", source_time=0, receive_time=0)
            check_hand_frame(f, handedness="left")


def test_webcam_source_reads_any_device_path(video_path, model_path, ctx):
    """source=webcam with a file as its 'device' (OpenCV opens both the same way): the live code path."""
    import time

    src = WebcamSource(WebcamSource.Config(camera=str(video_path)), ctx)
    src.start()
    try:
        frames = []
        for _ in range(12):
            out = src.read()
            if out:
                frames.append(out["hand"])
    finally:
        src.stop()
    assert len(frames) >= 10
    for f in frames:
        check_hand_frame(f, source="webcam", now_wall=time.time())
    assert src.stats()["mediapipe_ms_p50"] > 0


def test_missing_camera_is_one_clear_line(ctx, model_path):
    from orca.errors import OrcaError

    src = WebcamSource(WebcamSource.Config(camera="/dev/video-does-not-exist"), ctx)
    with pytest.raises(OrcaError, match="cannot open camera '/dev/video-does-not-exist': no such device"):
        src.start()
    src.stop()
    src = WebcamSource(WebcamSource.Config(camera=97), ctx)  # an index nothing answers: OpenCV's log stays quiet
    with pytest.raises(OrcaError, match="cannot open camera 97"):
        src.start()
    src.stop()


def test_preview_drawing_marks_the_hand(video_path, model_path):
    import cv2

    from orca.teleop.mediapipe_hands import HandTracker, draw_landmarks

    img = cv2.VideoCapture(str(video_path)).read()[1]
    tracker = HandTracker(model_path)
    try:
        dets = tracker.detect(img[:, :, ::-1], 0.0)
    finally:
        tracker.close()
    drawn = draw_landmarks(img, dets, mirror=True)
    assert drawn.shape == img.shape
    changed = np.any(drawn != cv2.flip(img, 1), axis=2)
    x, y = (dets[0].image[9, :2] * [img.shape[1], img.shape[0]]).astype(int)
    assert changed.sum() > 500 and changed[y - 6 : y + 7, img.shape[1] - 1 - x - 6 : img.shape[1] - 1 - x + 7].any()
