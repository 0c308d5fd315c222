"""Sweeps: many co-simulation runs (scenarios × seeds) at once.

On one machine the runs go to a pool of processes (each run opens its own
pybullet connection, so runs never share a world). On a
cluster, pass any executor with the ``concurrent.futures`` shape — ``submit(fn,
*args)`` returning futures with ``result()`` — for example Dask's
``distributed.Client`` or ``client.get_executor()``, or Ray through the
three-line adapter in docs/cosim.md. A run is described
by plain data (the network as its document, the scenario's name, the seed and
the minutes), so it pickles to any worker that has gaitnet installed.
"""

from __future__ import annotations

import os
from concurrent.futures import Executor, ProcessPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from dataclasses import dataclass
from typing import Any, Callable, Iterable

from ...network import Network
from ...network.document import network_from_document, network_to_document

from ..runtime.budget import ctrl_c_pending


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C during a sweep: ``results`` holds the runs that finished, in plan order."""

    def __init__(self, results: list[dict]) -> None:
        super().__init__(f"{len(results)} runs finished")
        self.results = results


@dataclass(frozen=True)
class SweepRun:
    scenario: str
    seed: int
    minutes: float


def run_one(document: dict, run: SweepRun) -> dict:
    """One co-simulation in this process; the metrics as ``CosimResult.as_dict`` gives them."""
    from .master import SCENARIOS, CoSimulation
    network = network_from_document(document)
    return CoSimulation(network, SCENARIOS[run.scenario], seed=run.seed).run(run.minutes * 60).as_dict()


def plan(scenarios: Iterable[str], seeds: Iterable[int], minutes: float) -> list[SweepRun]:
    return [SweepRun(name, seed, minutes) for name in scenarios for seed in seeds]


def sweep(network: Network, runs: list[SweepRun], workers: int | None = None, executor: Executor | Any = None,
          progress: Callable[[int, int], None] | None = None) -> list[dict]:
    """Run every ``run``; results come back in the order of ``runs`` whatever order they finish in."""
    document = network_to_document(network)
    own = executor is None
    if own:
        workers = workers or max(1, min(len(runs), os.cpu_count() or 1))
        # each worker in a process group of its own: the terminal's Ctrl-C reaches only the command,
        # which decides (its mark is polled below) and kills the workers by pid when cut short
        executor = ProcessPoolExecutor(max_workers=workers, initializer=os.setpgrp)
    finished = False
    try:
        futures = [executor.submit(run_one, document, run) for run in runs]
        results: list[dict] = []
        try:
            for future in futures:          # in submission order: any future with result() will do
                result = _wait(future)
                if result.get("interrupted"):   # the worker saw the Ctrl-C too: its run is partial
                    raise KeyboardInterrupt
                results.append(result)
                if progress is not None:
                    progress(len(results), len(runs))
        except KeyboardInterrupt:
            for future in futures:          # a cluster's queued runs are withdrawn, as the pool's are
                future.cancel()
            raise SweepInterrupted(results) from None
        finished = True
        return results
    finally:
        if own:
            workers_left = list(getattr(executor, "_processes", {}).values())
            if not finished:                # cut short: the pool's workers go now, by pid, not after their runs
                for process in workers_left:
                    process.kill()
            executor.shutdown(wait=True, cancel_futures=True)
            for process in workers_left:
                process.join(timeout=5)


def _wait(future) -> dict:
    """A future's result, looking at Ctrl-C's mark while it is not ready."""
    while True:
        try:
            return future.result(timeout=0.2)
        except FutureTimeout:
            if ctrl_c_pending():
                raise KeyboardInterrupt from None
