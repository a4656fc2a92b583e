"""Seeing the robot: the meshcat view and HTML replays (server on 127.0.0.1), headless Chromium
screenshots.
"""
from .browser import CHROMIUM_NAMES, find_chromium, screenshot
from .meshcat_server import LOCALHOST, MeshcatServer, start_server
from .viewer import DEFAULT_CAMERA, MESHCAT_JS, ReplayRecorder, RobotViewer, record_run

__all__ = ['find_chromium', 'screenshot', 'CHROMIUM_NAMES', 'MeshcatServer', 'start_server', 'LOCALHOST', 'RobotViewer', 'ReplayRecorder', 'record_run', 'DEFAULT_CAMERA', 'MESHCAT_JS']
