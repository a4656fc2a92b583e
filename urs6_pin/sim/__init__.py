"""The plant: the simulator behind the ``Robot`` interface (motors, drives, encoders, end stops,
closure guard), the peg-block contact, the simulated camera process of the vision link, and the rendered
camera as a ``measure()`` callable (``RenderedCamera``: what the calibration measures with).
"""
from .contact import CompliantContact, Contact, HoleBlock, PegContactModel, peg_contacts
from .rendered_camera import RenderedCamera
from .simulator import MAX_SUBDIVISIONS, BaseMotion, SimulationDiverged, Simulator
from .vision_process import CameraConfig, DirectLink, SimulatedVision, VisionLinkError

__all__ = ['HoleBlock', 'Contact', 'PegContactModel', 'peg_contacts', 'CompliantContact', 'Simulator', 'BaseMotion', 'SimulationDiverged', 'MAX_SUBDIVISIONS', 'CameraConfig', 'SimulatedVision', 'DirectLink', 'VisionLinkError', 'RenderedCamera']
