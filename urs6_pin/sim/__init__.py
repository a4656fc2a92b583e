"""The plant: the simulator behind the ``Robot`` interface (motors, drives, encoders, end stops,
closure guard), the peg-block contact, and the simulated camera process of the vision link.
"""
from .contact import CompliantContact, Contact, HoleBlock, PegContactModel, peg_contacts
from .simulator import MAX_SUBDIVISIONS, BaseMotion, SimulationDiverged, Simulator
from .vision_process import CameraConfig, DirectLink, SimulatedVision, VisionLinkError

__all__ = ['HoleBlock', 'Contact', 'PegContactModel', 'peg_contacts', 'CompliantContact', 'Simulator', 'BaseMotion', 'SimulationDiverged', 'MAX_SUBDIVISIONS', 'CameraConfig', 'SimulatedVision', 'DirectLink', 'VisionLinkError']
