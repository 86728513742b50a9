"""Render stage: LaTeX tables, figures and text macros formatted from metric JSON files only.

Nothing here computes a metric: means, sample standard deviations over seeds and ratios
of those are the only arithmetic. Every output carries the provenance of its inputs.
"""
