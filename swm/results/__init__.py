"""The metric store: what turns metric files into named numbers with their lineage.

``load`` reads the metric files into one store (``Metrics``), ``quantities`` names the
numbers a table, a macro or a claim asks of it, ``lineage`` records which files and fields
each number came from, and ``latex`` formats them. Render, reproduction and audit sit side by
side on top of this package; it imports none of them.
"""
