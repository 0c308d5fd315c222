"""verify.timed.search: the bound searches bracket the exact bound."""

from __future__ import annotations

import pytest

from gaitnet.verify.timed import ccore
from gaitnet.verify.timed.modes import Mode

from timed_models import compiled, hexapod, needs_cc, quick


@needs_cc
@pytest.mark.slow
def test_bound_searches_bracket_the_exact_bound():
    """hull >= episode-exact >= exact for every bound (the exact search is the reference)."""
    from gaitnet.verify.timed.observers import episodes
    net = quick(hexapod())
    _, _, ts = compiled(net, links="delayed", faults=1)
    for name, episode in episodes(net, ts).items():
        binary = ccore.build(ccore.model_source(ts, [], episode, 3600 * 600, None, list(ts.facts.steps)))
        hull, hybrid, exact = (ccore.run(binary, mode, None, None, None, False).sup for mode in (Mode.HULL, Mode.EXACT_IN_EPISODE, Mode.EXACT_INCLUSION))
        if exact is not None:
            assert hull >= hybrid >= exact, name
        else:
            assert hull is None and hybrid is None, name
