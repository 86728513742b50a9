"""The names of a split's files and of the subsets of its transitions: the code's, and the
config schema's enums of them (``swm.config.schema`` takes them from here)."""

SPLITS = ("train", "val", "test")  # the files of an episode-level split
SUBSETS = ("hard", "all")  # which transitions of a split a job uses
