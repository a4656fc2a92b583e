"""The module paths of urs6 0.1 (one flat ``urs6_pin`` package, the scenarios
inside ``controllers``), kept working for one release as aliases of the
modules' new homes in the layered layout (``README.md``, "Layout").

``import urs6_pin.kinematics``, ``from urs6_pin.workspace import classify`` and
``controllers.peg_in_hole.run_trial`` still work: each old name is the new
module itself (not a copy), and the first use of one emits a
``DeprecationWarning`` naming the new path.  Nothing in this repository uses
them; they go in the release after 0.2.
"""
from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import warnings

__all__ = ["URS6_PIN_ALIASES", "CONTROLLERS_ALIASES", "install", "module_getattr"]

URS6_PIN_ALIASES = {
    "legs": "urs6_pin.model.legs", "kinematics": "urs6_pin.model.kinematics", "design": "urs6_pin.model.design",
    "design_writer": "urs6_pin.model.design_writer", "statics": "urs6_pin.model.statics",
    "parts": "urs6_pin.description.parts", "urdf": "urs6_pin.description.urdf", "mjcf": "urs6_pin.description.mjcf",
    "closed_loop": "urs6_pin.dynamics.closed_loop", "feedforward": "urs6_pin.dynamics.feedforward",
    "friction": "urs6_pin.dynamics.friction", "clearance": "urs6_pin.collision.clearance",
    "contact": "urs6_pin.sim.contact", "pose_link": "urs6_pin.vision.pose_link",
    "workspace": "urs6_pin.analysis.workspace", "force": "urs6_pin.analysis.force",
    "geometry": "urs6_pin.analysis.geometry", "synthesis": "urs6_pin.analysis.synthesis",
    "figures": "urs6_pin.analysis.figures", "viewer": "urs6_pin.viz.viewer",
    "meshcat_server": "urs6_pin.viz.meshcat_server", "browser": "urs6_pin.viz.browser", "cli": "urs6_cli.cli",
}
"""Old ``urs6_pin.<name>`` -> new module.  ``dynamics``, ``sim``, ``collision``
and ``vision`` are packages now, under their old names, exporting the same
public names (they need no alias), but for the three changes README.md lists
under "Module paths of 0.1" (``vision.marker_in_camera`` takes ``T_B_C``; the
test-only pose samplers left the library; ``urdf_geometry_model`` is in
``description.urdf``)."""

CONTROLLERS_ALIASES = {
    "demo": "controllers.scenarios.demo", "peg_in_hole": "controllers.scenarios.peg_in_hole",
    "vision_scene": "controllers.scenarios.vision_scene", "vision_link": "urs6_pin.sim.vision_process",
    "response": "controllers.scenarios.free_return",
}
"""Old ``controllers.<name>`` -> new module (``response``'s fit is in
:mod:`urs6_pin.analysis.response`, and re-exported by the scenario)."""


class _AliasFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Imports an old dotted name as the module at its new path."""

    def __init__(self, package: str, aliases: dict[str, str]):
        self.package, self.aliases = package, aliases

    def find_spec(self, fullname, path=None, target=None):
        head, _, leaf = fullname.rpartition(".")
        if head == self.package and leaf in self.aliases:
            return importlib.util.spec_from_loader(fullname, self)
        return None

    def create_module(self, spec):
        return _new_module(self.package, self.aliases, spec.name.rpartition(".")[2])

    def exec_module(self, module):
        pass


def _new_module(package: str, aliases: dict[str, str], leaf: str):
    new = aliases[leaf]
    warnings.warn(f"{package}.{leaf} is now {new}; the old path goes in the next release", DeprecationWarning,
                  stacklevel=3)
    return importlib.import_module(new)


def install(package: str, aliases: dict[str, str]) -> None:
    """Make the old dotted names ``package.<leaf>`` import as their new modules (once per package)."""
    if not any(isinstance(f, _AliasFinder) and f.package == package for f in sys.meta_path):
        sys.meta_path.append(_AliasFinder(package, aliases))


def module_getattr(package: str, aliases: dict[str, str]):
    """A module ``__getattr__`` for ``package``: ``package.<old leaf>`` is the new module."""

    def __getattr__(name):
        if name in aliases:
            return importlib.import_module(f"{package}.{name}")
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    return __getattr__
