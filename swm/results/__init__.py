"""The metric store: what turns metric files into named numbers with their lineage.

``load`` reads the metric files into one store (``Metrics``), ``quantities`` names the
numbers a table, a macro or a claim asks of it, ``lineage`` records which files and fields
each number came from, ``latex`` formats them, ``macros`` computes numbers.tex's macros,
``conditions`` orders and labels the planning conditions, ``verb`` is what every verb
that renders them shares, and ``outputs`` and ``reads`` are the outputs render's modules
declare and what each reads under a config. Render, reproduction and audit sit side by side on top of this
package; it imports none of them.
"""
