"""The per-context cache of GL objects (tplib._workspace), with stand-ins for GL objects."""
import pytest

from tplib._workspace import ContextCache


class Obj:
    def __init__(self, name):
        self.name, self.released = name, False

    def release(self):
        assert not self.released, f"{self.name} released twice"
        self.released = True


def test_entries_are_per_context_and_made_once():
    cache, a, b = ContextCache(), object(), object()
    first = cache.get(a, "quad", lambda: Obj("a"))
    assert cache.get(a, "quad", lambda: Obj("again")) is first
    other = cache.get(b, "quad", lambda: Obj("b"))
    assert other is not first and len(cache) == 2
    cache.release(a)
    assert first.released and not other.released and len(cache) == 1
    assert cache.peek(a, "quad") is None and cache.peek(b, "quad") is other


def test_least_recently_used_goes_first_and_tuples_are_released_whole():
    cache, ctx = ContextCache(keep=2), object()
    one = cache.get(ctx, 1, lambda: (Obj("1a"), Obj("1b")))
    two = cache.get(ctx, 2, lambda: Obj("2"))
    cache.get(ctx, 1, lambda: None)          # 1 used again: 2 is now the oldest
    three = cache.get(ctx, 3, lambda: Obj("3"))
    assert two.released and not any(o.released for o in one) and not three.released


def test_put_releases_what_it_replaces():
    cache, ctx = ContextCache(), object()
    small = cache.put(ctx, "buffer", Obj("small"))
    big = cache.put(ctx, "buffer", Obj("big"))
    assert small.released and not big.released and cache.peek(ctx, "buffer") is big


def test_keep_must_be_positive():
    with pytest.raises(ValueError, match="keep must be at least 1"):
        ContextCache(keep=0)
