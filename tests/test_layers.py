"""The architecture the folders show: no import cycle between modules, nothing
in ``urs6_pin`` imports ``controllers``, the README's layout tables name the
tree as it is, and the 0.1 module paths still resolve (for one release) to the
modules at their new homes.  The layers themselves are import-linter's
contracts in ``pyproject.toml`` (``lint-imports`` in ``.ci/run``)."""
from __future__ import annotations

import re
import subprocess
import sys
import textwrap
from pathlib import Path

import grimp
import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("urs6_pin", "controllers", "urs6_cli", "robot_description")


def import_cycles(*packages: str) -> list[list[str]]:
    """The strongly connected components (more than one module) of the graph
    of module imports inside ``packages`` (imports inside functions count)."""
    g = grimp.build_graph(*packages, include_external_packages=False)
    index, low, stack, on, comps, n = {}, {}, [], set(), [], [0]

    def visit(v):  # Tarjan, iterative enough for a graph of ~100 modules
        index[v] = low[v] = n[0]
        n[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(g.find_modules_directly_imported_by(v)):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                comps.append(sorted(comp))

    for v in sorted(g.modules):
        if v not in index:
            visit(v)
    # a package's __init__ re-exporting its modules is not a cycle with them: drop the edges module -> its package
    return [c for c in comps if not _only_through_package_inits(g, c)]


def _only_through_package_inits(g, comp: list[str]) -> bool:
    """True if the component closes only through imports of a package's own ``__init__`` by its submodules."""
    edges = {(a, b) for a in comp for b in g.find_modules_directly_imported_by(a) if b in comp
             and not a.startswith(b + ".")}
    nodes = set(comp)
    # a cycle remains if the graph without those edges still has one
    adj = {v: [b for a, b in edges if a == v] for v in nodes}
    seen, done = set(), set()

    def has_cycle(v):
        seen.add(v)
        for w in adj[v]:
            if w in seen and w not in done:
                return True
            if w not in seen and has_cycle(w):
                return True
        done.add(v)
        return False

    return not any(has_cycle(v) for v in nodes if v not in seen)


def test_no_import_cycle():
    assert import_cycles(*PACKAGES) == []


def test_the_cycle_check_can_fail(tmp_path, monkeypatch):
    pkg = tmp_path / "cyc"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("def f():\n    from cyc import b  # inside a function: still a cycle\n")
    (pkg / "b.py").write_text("from cyc import a\n")
    (pkg / "c.py").write_text("from cyc import a\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    assert import_cycles("cyc") == [["cyc.a", "cyc.b"]]


def test_nothing_in_urs6_pin_imports_controllers():
    g = grimp.build_graph("urs6_pin", "controllers", include_external_packages=False)
    assert g.find_shortest_chain(importer="urs6_pin", imported="controllers", as_packages=True) is None


def _layout_rows() -> tuple[set[str], set[str]]:
    """The modules the README's layout tables name: those in a row's first
    column (``urs6_pin.model.design``, ``design_writer`` beside it standing for
    ``urs6_pin.model.design_writer``), and a package row's sub-modules named in
    its second column (`` `parts` `` in the row of ``urs6_pin.description``)."""
    text = (ROOT / "README.md").read_text()
    section = text.split("## Layout", 1)[1].split("\n## ", 1)[0]
    first_col, described = set(), set()
    for line in section.splitlines():
        if not line.startswith("| `"):
            continue
        cols = line.split("|")
        names = re.findall(r"`([\w./]+)`", cols[1])
        if not names:
            continue
        head = names[0]
        parent = head.rsplit(".", 1)[0]
        first_col.add(head)
        first_col.update(n if "." in n else f"{parent}.{n}" for n in names[1:])
        described.update(f"{head}.{n}" for n in re.findall(r"`(\w+)`", cols[2]))
    return first_col, described


def _tree_modules() -> set[str]:
    """Dotted names of the library's modules and sub-packages (``__init__`` as the package)."""
    out = set()
    for top in ("urs6_pin", "controllers", "urs6_cli"):
        for p in (ROOT / top).rglob("*.py"):
            rel = p.relative_to(ROOT).with_suffix("")
            parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
            if len(parts) > 1:
                out.add(".".join(parts))
    return out


def test_the_readme_layout_names_every_module_of_the_tree():
    first_col, described = _layout_rows()
    tree = _tree_modules()
    missing = sorted(tree - first_col - described)
    stale = sorted(n for n in first_col if n.startswith(("urs6_pin.", "controllers.", "urs6_cli.")) and n not in tree)
    assert not missing and not stale, f"README layout: missing {missing}, no such module {stale}"


LEGACY = textwrap.dedent("""
    import warnings
    warnings.simplefilter("error")          # the first use of an old path warns
    import controllers as ctl
    try:
        ctl.peg_in_hole
    except DeprecationWarning as w:
        assert "controllers.scenarios.peg_in_hole" in str(w), w
    warnings.simplefilter("ignore")
    import controllers.scenarios.peg_in_hole as new
    assert ctl.peg_in_hole is new and ctl.peg_in_hole.run_trial is new.run_trial
    import urs6_pin.kinematics as old_kin, urs6_pin.model.kinematics as kin
    assert old_kin is kin
    from urs6_pin.workspace import classify
    from urs6_pin.analysis.workspace import classify as c2
    assert classify is c2
    from controllers.response import fit_damped_oscillation
    from urs6_pin.analysis.response import fit_damped_oscillation as f2
    assert fit_damped_oscillation is f2
    import urs6_pin as u
    assert u.synthesis is __import__("urs6_pin.analysis.synthesis", fromlist=["x"])
    try:
        ctl.no_such_module
    except AttributeError:
        pass
    else:
        raise SystemExit("an unknown name must stay an AttributeError")
    print("ok")
""")


def test_the_01_module_paths_are_the_new_modules_for_one_release():
    """In a fresh interpreter: ``ctl.peg_in_hole.run_trial`` (issue 10's public name), old dotted imports and
    attribute access give the very module at its new path, and warn once."""
    out = subprocess.run([sys.executable, "-c", LEGACY], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr


@pytest.mark.parametrize("name", ["peg_in_hole", "demo", "vision_scene", "vision_link", "response"])
def test_every_controllers_alias_names_an_existing_module(name):
    import importlib

    from urs6_pin import legacy_paths
    assert importlib.util.find_spec(legacy_paths.CONTROLLERS_ALIASES[name]) is not None


def test_every_urs6_pin_alias_names_an_existing_module():
    import importlib

    from urs6_pin import legacy_paths
    missing = [v for v in legacy_paths.URS6_PIN_ALIASES.values() if importlib.util.find_spec(v) is None]
    assert not missing
