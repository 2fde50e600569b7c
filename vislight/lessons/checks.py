"""The check vocabulary of a lesson's tasks: small, declarative, no code evaluated.

A check is a TOML inline table, one of::

    { key = "objects.0.material.shininess", op = ">", value = 45 }     # a scene value
    { quantity = "highlight_half_width_deg", object = 0, op = "<", value = 10 }
    { quantity = "diffuse_term", object = 0, channel = "r", op = "<", value = 0.01 }
    { all = [ {...}, {...} ] }                                        # every one holds
    { any = [ {...}, {...} ] }                                        # one of them holds

``key`` is a dotted scene key as ``--set`` takes it, read as drawn: a shading key
(``shading.terms``, ``objects.0.shading.model``) is the shading an object is drawn with,
the scene's ``[shading]`` with the object's override over it; ``shading.<field>`` holds
when it holds for every object. ``quantity`` names one of
:data:`vislight.lessons.quantities.QUANTITIES` (measured on the scene); ``object``
defaults to 0; ``channel`` (``r``, ``g``, ``b``, ``max``, ``min``, ``sum``; default
``max``) reduces a per-channel quantity. Operators: ``<  <=  >  >=  ==  !=`` (numbers
compared with a relative tolerance of 1e-9; lists item by item), ``between`` (``value =
[lo, hi]``, both included), ``in`` / ``not_in`` (``value`` a list), ``contains`` /
``excludes`` (the scene value is a list, ``value`` one item).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from vislight.core.errors import SceneError
from vislight.lessons.quantities import CHANNELS, QUANTITIES, pick_channel
from vislight.scene.document import get_value
from vislight.scene.load import canonical_key

OPS = ("<", "<=", ">", ">=", "==", "!=", "between", "in", "not_in", "contains", "excludes")


@dataclass(frozen=True)
class Check:
    """One parsed check (see the module docstring)."""

    op: str = "=="
    value: Any = None
    key: str | None = None
    quantity: str | None = None
    object: int = 0
    channel: str | None = None
    all: tuple[Check, ...] = ()
    any: tuple[Check, ...] = ()

    def measure(self, scene, cache: dict | None = None) -> Any:
        """The value the check compares: the scene value or the measured quantity.

        ``cache`` (a dict kept for one scene) measures each quantity of an object once.
        """
        if self.key is not None:
            try:
                drawn = _drawn_shading(scene, self.key)
                return drawn[0] if drawn is not None else get_value(scene, self.key)
            except (KeyError, IndexError, TypeError, AttributeError, ValueError):
                return None
        if self.object >= len(scene.objects):
            return None
        q = QUANTITIES[self.quantity]
        memo = (self.quantity, self.object)
        if cache is not None and memo in cache:
            value = cache[memo]
        else:
            try:
                value = q(scene, self.object)
            except (ValueError, ArithmeticError):  # a degenerate state: not met
                value = None
            if cache is not None:
                cache[memo] = value
        if value is None:
            return None
        return pick_channel(value, self.channel) if q.rgb else value

    def met(self, scene, cache: dict | None = None) -> bool:
        """Whether the check holds for ``scene`` (``cache``: see :meth:`measure`)."""
        if self.all:
            return all(c.met(scene, cache) for c in self.all)
        if self.any:
            return any(c.met(scene, cache) for c in self.any)
        if self.key is not None:
            try:
                drawn = _drawn_shading(scene, self.key)
            except (KeyError, IndexError, TypeError, AttributeError, ValueError):
                return False
            if drawn is not None:  # what every object it names is drawn with
                return all(compare(v, self.op, self.value) for v in drawn)
        return compare(self.measure(scene, cache), self.op, self.value)

    def leaves(self) -> list[Check]:
        """The simple checks inside (itself when it is one)."""
        if self.all or self.any:
            return [leaf for c in (*self.all, *self.any) for leaf in c.leaves()]
        return [self]


def _drawn_shading(scene, key: str) -> list[Any] | None:
    """The drawn values of a shading key, one per object it names (None: not one).

    ``shading.<field>``: every object's (the scene's ``[shading]`` and each object's
    override over it); ``objects.<i>.shading.<field>``: object i's.

    >>> from vislight.scene import parse_scene
    >>> s = parse_scene({"objects": [{}, {"shading": {"terms": ["ambient"]}}]})
    >>> _drawn_shading(s, "shading.terms")
    [['ambient', 'diffuse', 'specular'], ['ambient']]
    >>> _drawn_shading(s, "objects.1.shading.terms"), _drawn_shading(s, "light.position")
    ([['ambient']], None)
    """
    parts = canonical_key(key).split(".")
    if len(parts) == 2 and parts[0] == "shading":
        indices = range(len(scene.objects))
    elif len(parts) == 4 and parts[0] == "objects" and parts[2] == "shading" \
            and parts[1].isascii() and parts[1].isdigit():
        indices = [int(parts[1])]
    else:
        return None
    return [scene.shading_for(i).model_dump()[parts[-1]] for i in indices]


def _equal(a: Any, b: Any) -> bool:
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b))
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b or a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return math.isclose(float(a), float(b), rel_tol=1e-9, abs_tol=1e-12)
    return a == b


def compare(got: Any, op: str, value: Any) -> bool:
    """Apply operator ``op`` to a measured value; ``None`` (undefined) never compares."""
    if got is None:
        return False
    if op == "==":
        return _equal(got, value)
    if op == "!=":
        return not _equal(got, value)
    if op in ("in", "not_in"):
        inside = any(_equal(got, v) for v in value)
        return inside if op == "in" else not inside
    if op in ("contains", "excludes"):
        if not isinstance(got, (list, tuple)):
            return False
        inside = any(_equal(g, value) for g in got)
        return inside if op == "contains" else not inside
    if isinstance(got, bool) or not isinstance(got, (int, float)):
        return False
    got = float(got)
    if op == "between":
        return float(value[0]) <= got <= float(value[1])
    return {"<": got < value, "<=": got <= value, ">": got > value, ">=": got >= value}[op]


def parse_check(data: Any, file: str, field: str) -> Check:
    """Validate one check table; a problem is a :class:`SceneError` naming the field."""
    if not isinstance(data, dict):
        raise SceneError("expected a check table ({ key/quantity, op, value } or { all = [...] })",
                         file, field)
    for group in ("all", "any"):
        if group in data:
            items = data[group]
            if set(data) != {group} or not isinstance(items, list) or not items:
                raise SceneError(f'"{group}" takes a non-empty list of checks and nothing beside it',
                                 file, field)
            parsed = tuple(parse_check(c, file, f"{field}.{group}[{i}]") for i, c in enumerate(items))
            return Check(**{group: parsed})
    known = {"key", "quantity", "object", "channel", "op", "value"}
    for k in data:
        if k not in known:
            raise SceneError(f'unknown key "{k}"; a check has {", ".join(sorted(known))}, all, any',
                             file, f"{field}.{k}")
    if ("key" in data) == ("quantity" in data):
        raise SceneError('expected exactly one of "key" (a scene value) or "quantity"', file, field)
    op = data.get("op", "==")
    if op not in OPS:
        raise SceneError(f"unknown operator {op!r}; expected one of {', '.join(OPS)}",
                         file, f"{field}.op")
    if "value" not in data:
        raise SceneError("a check needs a value to compare with", file, f"{field}.value")
    value = data["value"]
    if op == "between" and not (isinstance(value, list) and len(value) == 2
                                and all(isinstance(v, (int, float)) for v in value)):
        raise SceneError('"between" needs value = [low, high]', file, f"{field}.value")
    if op in ("in", "not_in") and not isinstance(value, list):
        raise SceneError(f'"{op}" needs a list of values', file, f"{field}.value")
    if op in ("<", "<=", ">", ">=") and (isinstance(value, bool) or not isinstance(value, (int, float))):
        raise SceneError(f'"{op}" needs a number', file, f"{field}.value")
    quantity = data.get("quantity")
    if quantity is not None and quantity not in QUANTITIES:
        raise SceneError(f"unknown quantity {quantity!r}; known: {', '.join(QUANTITIES)}",
                         file, f"{field}.quantity")
    channel = data.get("channel")
    if channel is not None and channel not in CHANNELS:
        raise SceneError(f"unknown channel {channel!r}; expected one of {', '.join(CHANNELS)}",
                         file, f"{field}.channel")
    index = data.get("object", 0)
    if isinstance(index, bool) or not isinstance(index, int) or index < 0:
        raise SceneError("expected an object index >= 0", file, f"{field}.object")
    key = data.get("key")
    if key is not None and not isinstance(key, str):
        raise SceneError("expected a dotted scene key as a string", file, f"{field}.key")
    return Check(op=op, value=value, key=key, quantity=quantity, object=index, channel=channel)
