"""LaTeX formatting shared by tables and macros: cells, integers, ratios, floats."""

from __future__ import annotations

import numpy as np


def mean_std(values: list[float]) -> tuple[float, float | None]:
    """Mean and sample standard deviation (None for a single seed: no fake ±0)."""
    arr = np.asarray(values, dtype=float)
    return float(arr.mean()), (float(arr.std(ddof=1)) if arr.size > 1 else None)


def fixed(x: float, digits: int = 3) -> str:
    text = f"{x:.{digits}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text  # no "-0.000"


def pm(values: list[float], digits: int = 3, bold: bool = False) -> str:
    """Math-mode body 'm \\pm s' (or 'm' for one seed), without the dollars."""
    m, s = mean_std(values)
    body = fixed(m, digits) if s is None else f"{fixed(m, digits)} \\pm {fixed(s, digits)}"
    return f"\\mathbf{{{body}}}" if bold else body


def ragged_columns(widths: list[float]) -> str:
    """A longtable's column spec: a left-aligned paragraph column per width (a fraction of the
    line; with their padding they should add up to less than one)."""
    return "@{}" + "".join(f">{{\\raggedright\\arraybackslash}}p{{{w:.3f}\\linewidth}}" for w in widths) + "@{}"


def cell(values: list[float], digits: int = 3, bold: bool = False) -> str:
    """A table cell '$m \\pm s$' over seeds."""
    return f"${pm(values, digits, bold)}$"


def integer(x: float) -> str:
    """6916 -> '6\\,916' (thin-space thousands separators, as in the paper)."""
    return f"{int(round(x)):,}".replace(",", "\\,")


def integer_cell(values: list[float]) -> str:
    """Counts identical over seeds print as one integer; differing ones as mean ± std."""
    if len(set(values)) == 1:
        return integer(values[0])
    m, s = mean_std(values)
    return f"${integer(m)} \\pm {integer(s)}$"


def factor(x: float) -> str:
    return f"{x:.1f}\\times"


def row(cells: list[str]) -> str:
    return " & ".join(cells) + " \\\\"


def tabular(spec: str, head: list[str], body: list[str]) -> str:
    """A booktabs tabular from finished lines (rows from ``row`` or rules such as \\cmidrule)."""
    lines = [f"\\begin{{tabular}}{{{spec}}}", "\\toprule", *head, "\\midrule", *body]
    return "\n".join([*lines, "\\bottomrule", "\\end{tabular}"])


def table(
    body: str, caption: str, label: str, wide: bool = False, size: str = "\\footnotesize", tabcolsep: str = "4pt"
) -> str:
    env = "table*" if wide else "table"
    return (
        f"\\begin{{{env}}}[t]\n\\caption{{{caption}}}\n\\label{{{label}}}\n"
        f"\\centering {size} \\setlength{{\\tabcolsep}}{{{tabcolsep}}}\n"
        f"{body}\n\\end{{{env}}}\n"
    )
