"""What one verb of `python -m swm` is: the ``CONTRACT`` its module declares (docs/architecture.md, "Verbs").

The CLI builds the verb's parser from the contract's arguments and runs its ``main`` on the
parsed job; the audit re-derives an artifact's numbers with its ``rebuild``
(``swm audit --recompute``). A render verb's contract is derived from its ``rendered``
(``swm.results.verb.rendering``), a metric kind's from its measure (``swm.eval.common.measuring``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass


class Argument:
    """One argument of a verb, in ``ArgumentParser.add_argument``'s own words, kept as data."""

    def __init__(self, *names: str, **options) -> None:
        self.names, self.options = names, options

    def add_to(self, parser) -> None:
        parser.add_argument(*self.names, **self.options)


@dataclass(frozen=True)
class Contract:
    """A verb: its ``arguments`` in command-line order; ``main(job)``, one parsed invocation's work
    (a ``swm.provenance.Job``); for a verb whose artifact records its numbers' lineage,
    ``rebuild(provenance)``: that artifact (text or None, lineage) made again from its provenance."""

    arguments: tuple[Argument, ...]
    main: Callable[..., None]
    rebuild: Callable[[dict], tuple] | None = None

    def add_arguments(self, parser) -> None:
        for argument in self.arguments:
            argument.add_to(parser)
