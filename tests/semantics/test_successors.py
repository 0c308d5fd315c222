"""The generated successor function computes exactly the defined successor relation."""

from __future__ import annotations

from collections import deque

import pytest

from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network


@pytest.mark.parametrize("links,faults,limit", [("atomic", 2, None), ("delayed", 1, 20_000)])
def test_generated_successors_agree_with_the_definition(links, faults, limit):
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(links=links, faults=faults))
    seen, queue = {ts.initial}, deque([ts.initial])
    while queue and (limit is None or len(seen) < limit):
        s = queue.popleft()
        fast, slow = ts.successors(s), ts.successors_reference(s)
        assert fast == slow
        for _, t in fast:
            if t not in seen:
                seen.add(t)
                queue.append(t)
    assert len(seen) > 1000
