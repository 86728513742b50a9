"""Evaluations of trained checkpoints; each writes a small, self-describing metric JSON."""
