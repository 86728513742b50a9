"""The paper against our numbers: its printed numbers beside ours (``compare``), every claim's
verdict under one statistical policy (``ledger``, ``checks``, ``equivalence``, ``papers``,
``judging``, ``causes``, ``claims``; the policy in the artifacts' words: ``policy``), how sure
each verdict is (``axes``, ``robustness``), and the one document of the whole reproduction
(``document``)."""
