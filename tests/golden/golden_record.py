"""The flat, bit-exact record of the Python golden harness and its comparison.

A record is a flat mapping ``key -> leaf``. Keys are paths (``"api/plan/cho2008/s_f[3,4]"``);
leaves are JSON scalars that keep every bit of the value they stand for:

* a float is ``float.hex()`` (``"0x1.3c0ca428c59fbp-12"``); a non-finite one also carries its
  64-bit pattern (``"nan:7ff8000000000000"``), so the sign and payload of a NaN count;
* a float array of at most ``SMALL`` elements gives one key per element (``name[i,j]``), so a
  change is reported element by element with its distance in ulps; a larger array gives its
  shape and the SHA-256 of its int64 view (``name#shape``, ``name#sha256``);
* integers, booleans, strings and None are kept as they are.

:func:`compare` lists the keys that differ, are missing or are new; :func:`describe` shows one
with the distance in ulps of two floats. :func:`write_baseline` / :func:`read_baseline` store
a record with its header as one JSON document, sorted keys, one key per line.
"""

from __future__ import annotations

import hashlib
import json
import math
import struct
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

#: Largest float array recorded element by element (a 6x6 matrix is; a trajectory is hashed).
SMALL = 64
_MISSING = "<missing>"


def float_leaf(x: float) -> str:
    """The bit-exact text of a float: float.hex(), plus the bit pattern when not finite."""
    x = float(x)
    if math.isfinite(x):
        return x.hex()
    return "%r:%016x" % (x, struct.unpack("<Q", struct.pack("<d", x))[0])


def leaf_float(text: Any) -> Optional[float]:
    """The float a leaf of :func:`float_leaf` stands for, or None if it is not one."""
    if not isinstance(text, str):
        return None
    if ":" in text and text.split(":")[0] in ("nan", "inf", "-inf"):
        return struct.unpack("<d", struct.pack("<Q", int(text.split(":")[1], 16)))[0]
    try:
        return float.fromhex(text) if "0x" in text else None
    except ValueError:
        return None


def ulps(a: float, b: float) -> int:
    """Distance between two finite doubles in units in the last place (steps of the ordered
    int64 view; +0 and -0 are 0 apart)."""
    def ordered(x: float) -> int:
        i = struct.unpack("<q", struct.pack("<d", x))[0]
        return i if i >= 0 else -(i & 0x7FFFFFFFFFFFFFFF)
    return abs(ordered(a) - ordered(b))


def _array_leaves(key: str, a: np.ndarray, out: Dict[str, Any]) -> None:
    if a.dtype == np.bool_ or np.issubdtype(a.dtype, np.integer):
        a64, leaf = np.ascontiguousarray(a, dtype=np.int64), int
    elif np.issubdtype(a.dtype, np.floating):
        a64, leaf = np.ascontiguousarray(a, dtype=np.float64), float_leaf
    else:
        raise TypeError("%s: cannot record an array of dtype %s" % (key, a.dtype))
    out[key + "#shape"] = "x".join(map(str, a64.shape))
    if a64.size <= SMALL:
        for idx in np.ndindex(*a64.shape):
            out["%s[%s]" % (key, ",".join(map(str, idx)))] = leaf(a64[idx])
    else:
        out[key + "#sha256"] = hashlib.sha256(a64.view(np.int64).astype("<i8").tobytes()).hexdigest()


def flatten(value: Any, key: str = "", out: Optional[Dict[str, Any]] = None) -> Dict[str, Any]:
    """The flat record of a nested value (dicts, lists/tuples, numpy arrays and scalars)."""
    out = {} if out is None else out
    if isinstance(value, dict):
        for k, v in value.items():
            flatten(v, "%s/%s" % (key, k) if key else str(k), out)
    elif isinstance(value, (list, tuple)):
        if not value:
            out[key + "#len"] = 0
        for i, v in enumerate(value):
            flatten(v, "%s[%d]" % (key, i), out)
    elif isinstance(value, np.ndarray):
        _array_leaves(key, value, out)
    elif value is None or isinstance(value, (bool, np.bool_)):
        out[key] = None if value is None else bool(value)
    elif isinstance(value, (int, np.integer)):
        out[key] = int(value)
    elif isinstance(value, (float, np.floating)):
        out[key] = float_leaf(value)
    elif isinstance(value, str):
        out[key] = value
    else:
        raise TypeError("%s: cannot record a %s" % (key, type(value).__name__))
    return out


def compare(expected: Dict[str, Any], got: Dict[str, Any]) -> List[Tuple[str, Any, Any]]:
    """(key, expected, got) of every key that differs, sorted by key; a key on one side only
    has ``"<missing>"`` on the other."""
    keys = sorted(set(expected) | set(got))
    return [(k, expected.get(k, _MISSING), got.get(k, _MISSING)) for k in keys
            if expected.get(k, _MISSING) != got.get(k, _MISSING)]


def describe(key: str, expected: Any, got: Any) -> str:
    """One line: the key, the expected and the got leaf, and their distance in ulps."""
    a, b = leaf_float(expected), leaf_float(got)
    extra = ""
    if a is not None and b is not None:
        if math.isfinite(a) and math.isfinite(b):
            extra = "  (%d ulp, rel %.3g)" % (ulps(a, b), abs(a - b) / max(abs(a), abs(b)))
        extra = extra or "  (%r -> %r)" % (a, b)
    return "%s: expected %r, got %r%s" % (key, expected, got, extra)


def report(diffs: List[Tuple[str, Any, Any]], limit: int = 20) -> str:
    """The first ``limit`` differences, one per line, and how many keys moved, went or came."""
    missing = sum(1 for _, _, g in diffs if g == _MISSING)
    new = sum(1 for _, e, _ in diffs if e == _MISSING)
    head = "%d key(s) differ (%d changed, %d missing from the new record, %d new)" % (
        len(diffs), len(diffs) - missing - new, missing, new)
    lines = [describe(*d) for d in diffs[:limit]]
    if len(diffs) > limit:
        lines.append("... and %d more (python tests/golden/python_golden.py lists them all)" % (len(diffs) - limit))
    return "\n".join([head] + lines)


def write_baseline(path, header: Dict[str, Any], record: Dict[str, Any]) -> None:
    """One JSON document: {"header": ..., "record": ...}, sorted keys, one key per line."""
    text = json.dumps({"header": header, "record": record}, sort_keys=True, indent=0, allow_nan=False)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text + "\n")


def read_baseline(path) -> Tuple[Dict[str, Any], Dict[str, Any]]:
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    return doc["header"], doc["record"]
