"""The zones against a brute-force reference: every operation of ``verify/timed/dbm.py`` on zones
hypothesis builds, compared with the set of integer clock valuations it stands for.

Every constraint the timed checker makes is closed and integer, so a zone is determined by its
integer points, and a canonical zone's entry D[i][j] is the largest x_i - x_j over them. The
reference keeps the points of a box [0, B]^n; each generated zone is bounded inside the box (time
passes only up to bounds <= B, as the search lets it pass only up to the commands' windows), so the
box loses nothing. Each step checks the operation's result point for point, and that the result is
canonical (every entry tight), which is what makes ``includes`` an entry-wise comparison.
"""

from __future__ import annotations

from itertools import product

import pytest
from hypothesis import given, settings, strategies as st

from gaitnet.verify.timed import dbm

B = 6               # the box: clock values 0..B


def points(z, n: int) -> set[tuple[int, ...]]:
    """The zone's integer valuations in the box, read off its constraints."""
    m = n + 1
    out = set()
    if dbm.is_empty(z):
        return out
    for p in product(range(B + 1), repeat=n):
        v = (0,) + p
        if all(z[i * m + j] >= dbm.INF or v[i] - v[j] <= z[i * m + j] for i in range(m) for j in range(m)):
            out.add(p)
    return out


def assert_canonical(z, n: int, pts: set) -> None:
    """A non-empty zone's every entry is attained: D[i][j] = max(x_i - x_j) over its points."""
    m = n + 1
    if not pts:
        assert dbm.is_empty(z)
        return
    assert not dbm.is_empty(z)
    for i in range(m):
        for j in range(m):
            best = max(((0,) + p)[i] - ((0,) + p)[j] for p in pts)
            assert z[i * m + j] == best, (i, j, z[i * m + j], best)


steps = st.one_of(
    st.tuples(st.just("constrain"), st.integers(0, 3), st.integers(0, 3), st.integers(-B, B)),
    st.tuples(st.just("delay"), st.lists(st.integers(0, B), min_size=3, max_size=3)),
    st.tuples(st.just("lower"), st.integers(1, 3), st.integers(0, B)),
    st.tuples(st.just("upper"), st.integers(1, 3), st.integers(0, B)),
    st.tuples(st.just("rebuild"), st.lists(st.one_of(st.none(), st.integers(1, 3)), min_size=1, max_size=3)),
)


def _apply(z, n: int, pts: set, step):
    """One operation on the zone and on its points; the new zone, its clock count and points."""
    kind = step[0]
    if kind == "constrain":
        i, j, c = min(step[1], n), min(step[2], n), step[3]
        if i == j:
            return z, n, pts
        v = lambda p: (0,) + p   # noqa: E731 - clock 0 is the constant
        return dbm.constrain(z, n, i, j, c), n, {p for p in pts if v(p)[i] - v(p)[j] <= c}
    if kind == "delay":       # let time pass up to each clock's bound, as the search does
        bounds = step[1][:n]
        grown = {tuple(x + d for x in p) for p in pts for d in range(B + 1)}
        return (dbm.upper_bounds(dbm.up(z, n), n, bounds), n,
                {q for q in grown if all(x <= b for x, b in zip(q, bounds))})
    if kind == "lower":
        i = min(step[1], n)
        return dbm.lower_bound(z, n, i, step[2]), n, {p for p in pts if p[i - 1] >= step[2]}
    if kind == "upper":
        i = min(step[1], n)
        return dbm.upper_bound(z, n, i, step[2]), n, {p for p in pts if p[i - 1] <= step[2]}
    sources = [None if s is None else min(s, n) for s in step[1]]
    image = {tuple(0 if s is None else p[s - 1] for s in sources) for p in pts}
    return dbm.rebuild(z, n, sources), len(sources), image


@pytest.mark.slow          # 1,500 zones: fewer let an untightened last row through (tried)
@settings(max_examples=1500, deadline=None, database=None, derandomize=True)
@given(st.integers(1, 3), st.lists(steps, min_size=1, max_size=10))
def test_every_operation_keeps_the_zone_its_points_and_canonical(n, ops):
    z, pts = dbm.zero(n), {(0,) * n}
    assert points(z, n) == pts
    for step in ops:
        if dbm.is_empty(z):
            break
        z, n, pts = _apply(z, n, pts, step)
        assert points(z, n) == pts, step
        assert_canonical(z, n, pts)
        if pts:
            for i in range(1, n + 1):
                assert dbm.clock_max(z, n, i) == max(p[i - 1] for p in pts)
                assert dbm.clock_min(z, n, i) == min(p[i - 1] for p in pts)


@settings(max_examples=200, deadline=None, database=None, derandomize=True)
@given(st.integers(1, 3), st.lists(steps, max_size=6), st.lists(steps, max_size=6))
def test_inclusion_is_the_subset_of_points(n, ops_a, ops_b):
    def build(ops):
        z, k, pts = dbm.zero(n), n, {(0,) * n}
        for step in ops:
            if step[0] == "rebuild" or dbm.is_empty(z):
                continue        # the same clocks on both sides
            z, k, pts = _apply(z, k, pts, step)
        return z, pts
    (a, pa), (b, pb) = build(ops_a), build(ops_b)
    if not dbm.is_empty(a) and not dbm.is_empty(b):
        assert dbm.includes(a, b) == (pb <= pa)
        assert dbm.includes(b, a) == (pa <= pb)


@settings(max_examples=200, deadline=None, database=None, derandomize=True)
@given(st.integers(1, 3), st.data())
def test_closure_decides_emptiness_and_tightens_every_entry(n, data):
    """Floyd-Warshall on an arbitrary set of bounds (inside the box): empty exactly when no integer
    point satisfies them, and otherwise canonical."""
    m = n + 1
    d = [dbm.INF] * (m * m)
    for i in range(m):
        d[i * m + i] = 0
        d[i * m] = min(d[i * m], B)          # x_i <= B
        d[i] = 0                             # x_i >= 0
    for _ in range(data.draw(st.integers(0, 4))):
        i, j = data.draw(st.integers(0, n)), data.draw(st.integers(0, n))
        if i != j:
            d[i * m + j] = min(d[i * m + j], data.draw(st.integers(-B, B)))
    raw = tuple(d)
    pts = points(raw, n)
    ok = dbm.closure(d, m)
    assert ok == bool(pts)
    if ok:
        assert points(tuple(d), n) == pts
        assert_canonical(tuple(d), n, pts)
