"""Fuzzing: hypothesis chooses the schedules (tie-breaks, faults, reaction delays) the engine runs.

``strategies`` draws schedules for any network; ``campaign`` runs them against
the properties until a time or example budget ends, shrinks what it finds, and
hands it over as a trace that replay re-executes.
"""

from .campaign import CampaignReport, FuzzTarget, campaign
from .strategies import Schedule, schedules

__all__ = ["CampaignReport", "FuzzTarget", "Schedule", "campaign", "schedules"]
