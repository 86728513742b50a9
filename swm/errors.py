"""Errors the CLI reports as one clear line instead of a traceback."""


class PipelineError(Exception):
    """Base of every error caused by bad input: config, data file or argument."""


class ArtifactError(PipelineError, ValueError):
    """An input file is missing, unreadable or not the artifact a verb expects."""
