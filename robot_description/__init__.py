"""Design data of the urs6 robot: ``urs6.yaml`` (the one source), the URDF and
loop closures generated from it (``urs6 urdf``).  A data package: import it
only to locate the files (``robot_description.PATH``)."""
from pathlib import Path

PATH = Path(__file__).resolve().parent
