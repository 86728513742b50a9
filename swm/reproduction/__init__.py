"""The paper against our numbers: its printed numbers beside ours (``compare``), every claim's
verdict under one statistical policy (``checks``, ``papers``, ``claims``), how sure each verdict
is (``robustness``), and the one document of the whole reproduction (``document``)."""
