"""Difference-bound matrices over closed integer constraints: the zones of the timed checker.

A zone over clocks ``x_1 .. x_n`` is stored as a flat tuple ``D`` of ``(n+1)^2``
integers, ``D[i*(n+1)+j]`` the least upper bound of ``x_i - x_j`` (``x_0`` is
the constant 0), ``INF`` where there is none. Every window of the compiled
system is closed and integer (``lo <= x <= hi``), so no constraint is ever
strict and a bound is a plain integer: no (bound, strictness) encoding is
needed. Zones are kept canonical (every entry a shortest path), which makes
inclusion an entry-wise comparison and lets each operation below restore
canonicity in O(n) or O(n^2) instead of a full O(n^3) closure.
"""

from __future__ import annotations

from typing import Sequence

INF = 1 << 60

Zone = tuple


def zero(n: int) -> Zone:
    """All n clocks equal to 0."""
    return (0,) * ((n + 1) * (n + 1))


def is_empty(z: Zone) -> bool:
    return z[0] < 0


def up(z: Zone, n: int) -> Zone:
    """Let time pass: drop the upper bounds x_i - 0 <= c (canonical stays canonical)."""
    m = n + 1
    d = list(z)
    for i in range(1, m):
        d[i * m] = INF
    return tuple(d)


def add(a: int, b: int) -> int:
    return INF if a >= INF or b >= INF else a + b


def upper_bounds(z: Zone, n: int, bounds: Sequence[int]) -> Zone:
    """Intersect with ``x_i <= bounds[i-1]`` for every clock, after ``up``.

    Only entries into clock 0 change, so a shortest path uses at most one new edge: the new
    bound of x_k is min over i of D[k][i] + bound_i, then every entry may shorten through 0.
    An empty result has D[0][0] < 0.
    """
    m = n + 1
    d = list(z)
    col = [0] * m
    for k in range(m):
        best = d[k * m] if k == 0 else INF
        row = k * m
        for i in range(1, m):
            v = d[row + i]
            if v < INF:
                v += bounds[i - 1]
                if v < best:
                    best = v
        col[k] = best
    if col[0] < 0:
        return (-1,) + tuple(d[1:])
    for k in range(m):
        d[k * m] = col[k]
    for k in range(1, m):
        ck = col[k]
        if ck >= INF:
            continue
        row = k * m
        for l in range(1, m):
            v = d[l]
            if v < INF and ck + v < d[row + l]:
                d[row + l] = ck + v
    return tuple(d)


def lower_bound(z: Zone, n: int, i: int, lo: int) -> Zone:
    """Intersect with ``x_i >= lo``."""
    return constrain(z, n, 0, i, -lo)


def upper_bound(z: Zone, n: int, i: int, hi: int) -> Zone:
    """Intersect with ``x_i <= hi``."""
    return constrain(z, n, i, 0, hi)


def rebuild(z: Zone, n: int, sources: Sequence[int | None]) -> Zone:
    """A zone over new clocks: new clock k is old clock ``sources[k]`` (1-based), or a clock
    reset to 0 where it is None. Old clocks not named are projected away. Canonical in, out."""
    m = n + 1
    src = [0] + [0 if s is None else s for s in sources]
    k = len(src)
    out = [0] * (k * k)
    for a in range(k):
        ra = src[a] * m
        base = a * k
        for b in range(k):
            out[base + b] = z[ra + src[b]]
    return tuple(out)


def includes(big: Zone, small: Zone) -> bool:
    """Is ``small`` a subset of ``big`` (both canonical, same clocks)?"""
    for a, b in zip(small, big):
        if a > b:
            return False
    return True


def clock_max(z: Zone, n: int, i: int) -> int:
    """The largest value of x_i in the zone (INF if unbounded)."""
    return z[i * (n + 1)]


def clock_min(z: Zone, n: int, i: int) -> int:
    return -z[i]


def constrain(z: Zone, n: int, i: int, j: int, c: int) -> Zone:
    """Intersect with ``x_i - x_j <= c`` (indices 0..n, 0 the zero clock), canonical in O(n^2)."""
    m = n + 1
    if z[i * m + j] <= c:
        return z
    if add(z[j * m + i], c) < 0:
        return (-1,) + tuple(z[1:])
    d = list(z)
    coli = [d[k * m + i] for k in range(m)]
    rowj = d[j * m:(j + 1) * m]
    for k in range(m):
        a = coli[k]
        if a >= INF:
            continue
        a += c
        row = k * m
        for l in range(m):
            b = rowj[l]
            if b < INF and a + b < d[row + l]:
                d[row + l] = a + b
    return tuple(d)


def closure(d: list[int], m: int) -> bool:
    """Floyd-Warshall in place; False if negative cycle (empty). Used only by tests and witnesses."""
    for k in range(m):
        rk = k * m
        for i in range(m):
            a = d[i * m + k]
            if a >= INF:
                continue
            ri = i * m
            for j in range(m):
                b = d[rk + j]
                if b < INF and a + b < d[ri + j]:
                    d[ri + j] = a + b
    return all(d[i * m + i] >= 0 for i in range(m))
