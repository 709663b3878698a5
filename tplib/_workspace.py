"""GL objects kept from one call to the next, per GL context (GL thread only).

One helper for the caches of the parts: the compute path's buffers, the noise volumes, the
parallax quad's textures and vertex buffer.  Entries are keyed by ``(id(ctx), key)``; with
``keep``, the least recently used entries beyond ``keep`` are released (a GL object, or a tuple
or list of them).
"""
from __future__ import annotations

from collections import OrderedDict
from typing import Callable


def _release(value) -> None:
    for obj in value if isinstance(value, (tuple, list)) else (value,):
        obj.release()


class ContextCache:
    """GL objects per context, least recently used first out.

    Parameters
    ----------
    keep : int, optional
        Most entries kept over all contexts (None: no bound).

    >>> class Obj:
    ...     released = False
    ...     def release(self): self.released = True
    >>> cache, ctx = ContextCache(keep=1), object()
    >>> a = cache.get(ctx, "a", Obj)
    >>> cache.get(ctx, "a", Obj) is a
    True
    >>> b = cache.get(ctx, "b", Obj)
    >>> a.released, b.released, len(cache)
    (True, False, 1)
    """

    def __init__(self, keep: int | None = None):
        if keep is not None and keep < 1:
            raise ValueError(f"keep must be at least 1 (or None), got {keep!r}")
        self.keep = keep
        self._items: OrderedDict = OrderedDict()

    def __len__(self) -> int:
        return len(self._items)

    def peek(self, ctx, key):
        """The entry for ``key`` in ``ctx``, or None (marks it recently used)."""
        full = (id(ctx), key)
        if full in self._items:
            self._items.move_to_end(full)
            return self._items[full]
        return None

    def get(self, ctx, key, make: Callable[[], object]):
        """The entry for ``key`` in ``ctx``, made by ``make()`` the first time."""
        value = self.peek(ctx, key)
        if value is None:
            value = self.put(ctx, key, make())
        return value

    def put(self, ctx, key, value):
        """Store ``value`` for ``key`` in ``ctx``, releasing what it replaces and what falls out
        beyond ``keep``; returns ``value``."""
        full = (id(ctx), key)
        old = self._items.pop(full, None)
        if old is not None and old is not value:
            _release(old)
        self._items[full] = value
        while self.keep is not None and len(self._items) > self.keep:
            _release(self._items.popitem(last=False)[1])
        return value

    def release(self, ctx) -> None:
        """Release and forget every entry of ``ctx``."""
        for full in [k for k in self._items if k[0] == id(ctx)]:
            _release(self._items.pop(full))
