"""The causes of the claims ledger: the sentence a claim not reproduced (or reproduced in
direction only) shows below its row, its numbers only as macros of numbers.tex
(``\\SparseLtwoNThree``), replaced here by their values from the same metric files, so no
number in it is typed."""

from __future__ import annotations

import fnmatch
import re

from swm.errors import ArtifactError
from swm.results.macros import Macros, compute
from swm.results.lineage import Lineage
from swm.results.load import Metrics

MACRO = re.compile(r"\\([A-Za-z]+)")
UNDIAGNOSED = "not yet diagnosed"  # the cause of a claim the ledger gives none


class Causes:
    """Cause sentences with their macros replaced by the values numbers.tex computes from the
    same metric files, on every seed of the build as the verdicts are (computed once, under a
    lineage of its own)."""

    def __init__(self, m: Metrics, cfg: dict, macros_file: str) -> None:
        self.m, self.cfg, self.macros_file, self._macros = m, cfg, macros_file, None

    def macros(self) -> Macros:
        """numbers.tex's macros on every seed of the build."""
        if self._macros is None:
            self._macros = compute(
                self.m.of_seeds(self.m.seeds(), Lineage()),
                {k: self.cfg[k] for k in ("objects", "fractions", "ablation") if k in self.cfg},
                self.macros_file,
            )
        return self._macros

    def text(self, cause: str) -> str:
        """The cause as LaTeX, each macro replaced by its value ('--' where numbers.tex skipped
        it): a cause quotes the seeds its claim is judged on."""
        if not MACRO.search(cause):
            return cause
        macros = self.macros()
        found = macros.lineage.numbers

        def value(match: re.Match) -> str:
            name = match[1]
            if name in found:
                self.m.lineage.replay(found[name]["reads"])
                return found[name]["text"]
            if name[0].islower():  # a LaTeX command (\emph) stays
                return match[0]
            if any(fnmatch.fnmatchcase(name, pattern) for pattern in macros.skipped) or name in macros.elsewhere:
                return "--"  # numbers.tex skips it on these metrics, or gives it at a count not studied here
            raise ArtifactError(f"claims: a cause names \\{name}, which numbers.tex neither defines nor skips")

        return MACRO.sub(value, cause)
