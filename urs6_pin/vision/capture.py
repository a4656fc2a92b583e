"""Frames from a real camera or a video file: :class:`CameraStream`, grey uint8 images over
``cv2.VideoCapture`` (what :class:`urs6_pin.vision.marker.MarkerDetector` takes).

    from urs6_pin.vision import CameraStream
    with CameraStream(0, size=(640, 480)) as stream:     # device index, or a file / stream URL
        for gray in stream: ...

A source that cannot be opened raises :class:`~urs6_pin.exceptions.InvalidInput`.
"""
from __future__ import annotations

import cv2
import numpy as np

from urs6_pin.exceptions import InvalidInput, Urs6Error

__all__ = ["CameraStream"]


class CameraStream:
    """Grey frames from a real camera (or a video file) through ``cv2.VideoCapture``.

    ``source``: device index or file/stream URL; ``size`` (width, height): requested frame size (the driver
    may refuse it: frames of another size raise :class:`Urs6Error` when ``size`` is given).  Iterating yields
    grey uint8 frames until the stream ends; ``read()`` returns one frame or None at the end.  Raises
    :class:`InvalidInput` when the source cannot be opened.  Use as a context manager, or call ``close()``.
    """

    def __init__(self, source=0, size=None, api: int = cv2.CAP_ANY):
        self.source = source
        self.size = None if size is None else (int(size[0]), int(size[1]))
        cap = cv2.VideoCapture(source, api)
        if not cap.isOpened():
            cap.release()
            raise InvalidInput(f"cannot open video source {source!r} (no such device, in use, or no permission; "
                               "list devices with `v4l2-ctl --list-devices` on Linux)")
        if self.size is not None:
            cap.set(cv2.CAP_PROP_FRAME_WIDTH, self.size[0])
            cap.set(cv2.CAP_PROP_FRAME_HEIGHT, self.size[1])
        self._cap = cap

    def read(self) -> np.ndarray | None:
        """Next frame as grey uint8 (h, w), or None at the end of the stream."""
        if self._cap is None:
            raise Urs6Error("the camera stream is closed")
        ok, frame = self._cap.read()
        if not ok or frame is None:
            return None
        gray = frame if frame.ndim == 2 else cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
        if self.size is not None and (gray.shape[1], gray.shape[0]) != self.size:
            raise Urs6Error(f"camera {self.source!r} gives {gray.shape[1]}x{gray.shape[0]} frames, "
                            f"{self.size[0]}x{self.size[1]} were requested")
        return gray

    def __iter__(self):
        while True:
            f = self.read()
            if f is None:
                return
            yield f

    def close(self) -> None:
        if self._cap is not None:
            self._cap.release()
            self._cap = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
