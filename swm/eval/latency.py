"""Verb `latency`: batch-1 CPU latency of a checkpoint's ``predict`` (see swm.eval.efficiency)."""

from swm.eval.efficiency import add_arguments, main_latency as main  # noqa: F401
