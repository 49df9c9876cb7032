"""Real cameras through OpenCV (orca.hardware.cameras), exercised with a video file as the device."""

from __future__ import annotations

import time

import numpy as np
import pytest

from orca.errors import OrcaError


def _video(path, colour_bgr=(0, 0, 255), size=(320, 240), frames=10, fps=30.0):
    import cv2

    w = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, size)
    assert w.isOpened()
    for _i in range(frames):
        img = np.zeros((size[1], size[0], 3), np.uint8)
        img[:] = colour_bgr
        img[:, : size[0] // 8] = (255, 255, 255)  # a white band on the left, cropped away for a square output
        w.write(img)
    w.release()
    return path


def test_fit_image_crops_to_the_aspect_then_resizes():
    from orca.hardware.cameras import fit_image

    wide = np.zeros((480, 640, 3), np.uint8)
    wide[:, :80] = 255  # left eighth white
    out = fit_image(wide, 224, 224)
    assert out.shape == (224, 224, 3)
    assert out.max() == 0  # the centre 480x480 square holds none of the white band
    tall = np.zeros((400, 100, 3), np.uint8)
    assert fit_image(tall, 50, 100).shape == (100, 50, 3)
    same = np.ones((48, 64, 3), np.uint8)
    assert fit_image(same, 64, 48) is same


def test_camera_stream_delivers_rgb_frames_at_the_stored_size(tmp_path):
    from orca.hardware.cameras import CameraStream

    cam = CameraStream("top", str(_video(tmp_path / "red.mp4")), width=48, height=48, fps=60.0)
    cam.start()
    try:
        time.sleep(0.3)  # a 10-frame file at 60 fps: it loops
        img = cam.latest()
        assert (img.camera, img.height, img.width) == ("top", 48, 48)
        r, g, b = img.pixels[..., 0].mean(), img.pixels[..., 1].mean(), img.pixels[..., 2].mean()
        assert r > 200 and g < 40 and b < 40  # BGR red on disk is RGB red here; the white band cropped off
        assert cam.frames > 10  # looped past the end of the file
    finally:
        cam.stop()


def test_missing_camera_names_the_option(tmp_path):
    from orca.hardware.cameras import CameraStream

    cam = CameraStream("wrist", str(tmp_path / "video9"), width=32, height=32)
    with pytest.raises(OrcaError, match=r"no such device; set sink\.cameras\.wrist="):
        cam.start()
