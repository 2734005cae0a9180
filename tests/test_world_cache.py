"""The one world cache: per thread, least recently used out first, a built flag for counting."""

import threading

from quadlib.evolution import WorldSpec
from quadlib.worlds import cache


class Closable:
    def __init__(self):
        self.closed = False

    def close(self):
        self.closed = True


def test_a_cached_world_is_built_once_and_then_reused():
    cache.clear_worlds()
    first, built_first = cache.cached("a", Closable)
    again, built_again = cache.cached("a", Closable)
    assert first is again and (built_first, built_again) == (True, False)


def test_the_least_recently_used_world_is_closed_beyond_the_size():
    cache.clear_worlds()
    a, _ = cache.cached("a", Closable, max_worlds=2)
    b, _ = cache.cached("b", Closable, max_worlds=2)
    cache.cached("a", Closable, max_worlds=2)  # a is now the most recently used
    cache.cached("c", Closable, max_worlds=2)
    assert (a.closed, b.closed, cache.cached_count()) == (False, True, 2)


def test_each_thread_has_its_own_worlds():
    cache.clear_worlds()
    mine, _ = cache.cached("a", Closable)
    theirs = []
    thread = threading.Thread(target=lambda: theirs.append(cache.cached("a", Closable)[0]))
    thread.start()
    thread.join()
    assert theirs[0] is not mine


def test_a_spec_is_cached_by_its_value():
    cache.clear_worlds()
    assert cache.cached_world(WorldSpec("sphere")) is cache.cached_world(WorldSpec("sphere"))
    assert cache.cached_world(WorldSpec("sphere")) is not cache.cached_world(WorldSpec("sphere", steps=3))


def test_clearing_closes_every_world():
    cache.clear_worlds()
    worlds = [cache.cached(k, Closable)[0] for k in "abc"]
    cache.clear_worlds()
    assert all(w.closed for w in worlds) and cache.cached_count() == 0
