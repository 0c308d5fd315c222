"""Executable semantics: behavior machines, the exhibition rule, compilation of a
network into one transition system, the discrete-event engine, traces and replay.

Imports only ``network``. Everything that runs a network (engine, checker,
fuzzer, co-simulation, Promela export) runs the one transition system compiled
here; see docs/semantics.md.
"""
