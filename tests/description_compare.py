"""Compare two texts of a generated robot description (the checked-in file
and the generator's output) as data: XML (URDF, MJCF) through xml.etree,
YAML (closures) through yaml.  Structure, element and attribute names,
comments and every word that is not a number must be equal; numbers equal
to ATOL + RTOL |x|.

The generator rounds to a quantum of at most 1e-12 (absolute) and 1e-11
(relative to a tensor's largest entry; urs6_pin.description.formatting), so
two honest texts differ by at most one quantum where a number sits on a
rounding boundary; the tolerances are 10 to 100 times that, and far below
any change of the design that matters (1e-9 m, rad; 1e-9 relative).
"""
import xml.etree.ElementTree as ET

import numpy as np
import yaml

ATOL = 1e-11
RTOL = 1e-9


def _floats(text: str):
    """The words of ``text`` as floats, or None if one is not a number."""
    try:
        return np.array([float(w) for w in text.split()])
    except ValueError:
        return None


def value_difference(a: str, b: str) -> str | None:
    """Why the attribute (or text) values ``a`` and ``b`` differ, or None."""
    fa, fb = _floats(a), _floats(b)
    if fa is None or fb is None or len(fa) == 0:
        return None if a.split() == b.split() else f"{a!r} != {b!r}"
    if len(fa) != len(fb):
        return f"{len(fa)} numbers != {len(fb)}: {a!r}, {b!r}"
    bad = ~(np.abs(fa - fb) <= ATOL + RTOL * np.maximum(np.abs(fa), np.abs(fb)))
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        return f"{a!r} != {b!r} (number {k}: {fa[k]!r} vs {fb[k]!r}, beyond {ATOL:g} + {RTOL:g} |x|)"
    return None


def _events(text: str) -> list:
    """The document as a flat list: ('start', tag, attributes), ('end', tag,
    text, tail), ('comment', text), ('pi', text); comments outside the root
    element included."""
    parser = ET.XMLPullParser(events=("start", "end", "comment", "pi"))
    parser.feed(text)
    parser.close()
    out = []
    for event, item in parser.read_events():
        if event == "start":
            out.append(("start", item.tag, dict(item.attrib)))
        elif event == "end":
            out.append(("end", item.tag, (item.text or "").strip(), (item.tail or "").strip()))
        else:
            out.append((event, (item.text or "").strip()))
    return out


def xml_differences(a: str, b: str, limit: int = 10) -> list[str]:
    """The differences between two XML texts (empty if equal as data), each
    naming where: the path of elements (``tag[name]``) and the attribute."""
    ea, eb = _events(a), _events(b)
    out, path = [], []
    for k, (x, y) in enumerate(zip(ea, eb)):
        if x[0] == "start":
            path.append(f"{x[1]}[{x[2].get('name', '')}]")
        where = "/".join(path) or "<document>"
        if x[0] == "end":
            path.pop()
        if x[:2] != y[:2]:
            out.append(f"{where}: item {k} is {x[:2]} in one text, {y[:2]} in the other")
            break                                   # the rest is out of step
        if x[0] == "start":
            if set(x[2]) != set(y[2]):
                out.append(f"{where}: attributes {sorted(x[2])} != {sorted(y[2])}")
            for name in sorted(set(x[2]) & set(y[2])):
                why = value_difference(x[2][name], y[2][name])
                if why:
                    out.append(f"{where} @{name}: {why}")
        else:
            for i in range(1, len(x)) if x[0] != "end" else range(2, 4):
                why = value_difference(x[i], y[i])
                if why:
                    out.append(f"{where} ({x[0]} text): {why}")
        if len(out) >= limit:
            return out
    if len(ea) != len(eb) and not out:
        out.append(f"{len(ea)} items != {len(eb)}: one text ends early")
    return out


def _yaml_differences(x, y, where: str, out: list) -> None:
    if isinstance(x, dict) and isinstance(y, dict):
        if list(x) != list(y):
            out.append(f"{where}: keys {list(x)} != {list(y)}")
        for k in x:
            if k in y:
                _yaml_differences(x[k], y[k], f"{where}.{k}", out)
    elif isinstance(x, list) and isinstance(y, list):
        if len(x) != len(y):
            out.append(f"{where}: {len(x)} items != {len(y)}")
        for k, (p, q) in enumerate(zip(x, y)):
            _yaml_differences(p, q, f"{where}[{k}]", out)
    elif (isinstance(x, (int, float)) and isinstance(y, (int, float))
          and not isinstance(x, bool) and not isinstance(y, bool)):
        why = value_difference(repr(float(x)), repr(float(y)))
        if why:
            out.append(f"{where}: {why}")
    elif type(x) is not type(y) or x != y:
        out.append(f"{where}: {x!r} != {y!r}")


def yaml_differences(a: str, b: str) -> list[str]:
    """The differences between two YAML texts: the data (numbers to the
    tolerance) and the comment lines."""
    out = []
    ca = [line for line in a.splitlines() if line.lstrip().startswith("#")]
    cb = [line for line in b.splitlines() if line.lstrip().startswith("#")]
    if ca != cb:
        out.append(f"comments differ: {ca} != {cb}")
    _yaml_differences(yaml.safe_load(a), yaml.safe_load(b), "<root>", out)
    return out
