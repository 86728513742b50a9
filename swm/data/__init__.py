"""Transition data: labels, generation, leakage-guarded splits."""
