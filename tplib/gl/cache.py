"""A bounded, least-recently-used cache of GL objects, per context.

Programs, query objects, scratch framebuffers, lookup textures: the GL layer and the passes
above it keep objects between calls so that a slider does not rebuild them.  Each such cache
is one :class:`ContextCache`: its entries are keyed by the context and a key of the caller's
choosing, the oldest are released when it holds more than ``maxsize``, and
:meth:`ContextCache.clear` releases every entry of one context (or of all).

>>> textures = ContextCache("triangle table", maxsize=4)            # doctest: +SKIP
>>> tex = textures.get_or_make(ctx, ("table", 256), lambda: make_table(ctx))

Use it on the GL thread only, as everything that holds GL objects.
"""
from __future__ import annotations

from collections import OrderedDict

_ALL: list["ContextCache"] = []


def release_value(value) -> None:
    """Release a cached value: an object with ``.release()``, or a tuple, list or dict
    (values) of them; anything else (numbers, numpy arrays, moderngl queries, which cannot
    be released) is left to the garbage collector."""
    if isinstance(value, dict):
        value = list(value.values())
    if isinstance(value, (tuple, list)):
        for item in value:
            release_value(item)
    elif callable(getattr(value, "release", None)):
        value.release()


class ContextCache:
    """Entries ``(context, key) -> value``, the least recently used released beyond ``maxsize``.

    Parameters
    ----------
    name : str
        What the cache holds, for messages and :func:`caches`.
    maxsize : int or None
        How many entries to keep, over all contexts; ``None``: no bound (for a fixed set of
        per-context objects).
    release : callable
        Called with each value that leaves the cache (evicted, discarded, cleared);
        default :func:`release_value`.
    """

    def __init__(self, name: str, maxsize: int | None = None, release=release_value):
        if maxsize is not None and (not isinstance(maxsize, int) or maxsize < 1):
            raise ValueError(f"maxsize must be a positive int or None, got {maxsize!r}")
        self.name = name
        self.maxsize = maxsize
        self._release = release
        self._entries: OrderedDict = OrderedDict()
        _ALL.append(self)

    def get(self, ctx, key, default=None):
        """The value for ``(ctx, key)``, now the most recently used; ``default`` if absent."""
        full = (id(ctx), key)
        if full not in self._entries:
            return default
        self._entries.move_to_end(full)
        return self._entries[full]

    def put(self, ctx, key, value):
        """Store ``value`` (releasing the value it replaces and the oldest beyond ``maxsize``);
        returns ``value``."""
        full = (id(ctx), key)
        old = self._entries.pop(full, None)
        if old is not None and old is not value:
            self._release(old)
        self._entries[full] = value
        while self.maxsize is not None and len(self._entries) > self.maxsize:
            _, evicted = self._entries.popitem(last=False)
            self._release(evicted)
        return value

    def get_or_make(self, ctx, key, make):
        """The value for ``(ctx, key)``, made by ``make()`` and stored on a miss."""
        full = (id(ctx), key)
        if full in self._entries:
            self._entries.move_to_end(full)
            return self._entries[full]
        return self.put(ctx, key, make())

    def discard(self, ctx, key) -> None:
        """Remove and release the value for ``(ctx, key)`` if there is one."""
        value = self._entries.pop((id(ctx), key), None)
        if value is not None:
            self._release(value)

    def clear(self, ctx=None) -> None:
        """Release every entry of ``ctx`` (of every context when ``None``)."""
        for full in [k for k in self._entries if ctx is None or k[0] == id(ctx)]:
            self._release(self._entries.pop(full))

    def items(self, ctx) -> list:
        """``(key, value)`` of ``ctx``'s entries, least recently used first (no reordering)."""
        return [(k[1], v) for k, v in self._entries.items() if k[0] == id(ctx)]

    def __len__(self) -> int:
        return len(self._entries)

    def __repr__(self) -> str:
        bound = "unbounded" if self.maxsize is None else f"max {self.maxsize}"
        return f"<ContextCache {self.name!r}: {len(self)} entries, {bound}>"


def caches() -> list[ContextCache]:
    """Every cache made in this process (to report sizes, or clear them all)."""
    return list(_ALL)


def clear_all(ctx=None) -> None:
    """Release the entries of ``ctx`` (of every context when ``None``) in every cache: what a
    lost context needs, since its objects are gone with it."""
    for cache in _ALL:
        cache.clear(ctx)
