"""Verification: named properties, the exhaustive checker, the Promela export for
SPIN, hypothesis fuzzing of event orderings, co-simulation regression and
runtime monitors.

Imports ``network``, ``semantics`` and ``plant`` only.
"""
