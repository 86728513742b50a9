# Tables, figures and text macros, formatted from metric files only. What each reads and the
# settings it takes are its module's declaration (swm.results.outputs); the planning metric
# lists (PLANNING_METRICS, PLANTIME_METRICS, BESIDE_METRICS) come from plan.smk.

from swm.results import macros as swm_macros
from swm.results.lineage import SUFFIX as LINEAGE

ABLATION = swm_config.ablation_names(
    config
)  # the sparsity sweep: model name -> lambda_s
FRACTIONS = swm_config.fraction_names(
    config
)  # the sample-efficiency series: name -> (base, fraction)


TABLES = outputs_of("tables")
FIGURES = outputs_of("figures")
MACRO_SETS = outputs_of("macros")
TABLE_INPUTS = {name: inputs for name, (inputs, _, _) in TABLES.items()}
FIGURE_INPUTS = {name: inputs for name, (inputs, _, _) in FIGURES.items()}
# the tables of the planning section (all_planning): those that read planning metrics alone
PLANNING_TABLES = [
    name
    for name in TABLES
    if all(kind == "planning" for kind, _, _ in swm_reads.reads("tables", name, config))
]
# numbers.tex reads the macro sets of reproducible metrics; timing.tex the timed ones
TIMED_SETS = [n for n, (_, e) in swm_outputs.declared("macros").items() if e["timed"]]
NUMBERS_INPUTS = sorted(
    {
        p
        for name, (inputs, _, _) in MACRO_SETS.items()
        if name not in TIMED_SETS
        for p in inputs
    }
)
TIMING_INPUTS = sorted(
    {
        p
        for name, (inputs, _, _) in MACRO_SETS.items()
        if name in TIMED_SETS
        for p in inputs
    }
)
NUMBERS_CONFIG = MACRO_SETS["paper"][1]
# what the macros are (swm/results/macros.py): an input of every job that computes them
MACRO_DECLARATIONS = swm_macros.FILE


rule table:
    input:
        metrics=lambda wildcards: TABLE_INPUTS[wildcards.table],
    output:
        tex=report(
            "tables/{table}.tex",
            caption="../report/table.rst",
            **report_place("table"),
        ),
        lineage=f"tables/{{table}}.tex{LINEAGE}",
    log:
        log_path("render", "table_{table}"),
    benchmark:
        bench_path("render", "table_{table}")
    wildcard_constraints:
        table="|".join(TABLE_INPUTS),
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        cfg=lambda wildcards: TABLES[wildcards.table][1],
        code=lambda wildcards: code_key("table", TABLES[wildcards.table][2]),
    shell:
        "python -m swm table {wildcards.table} --out {output.tex} --config {params.cfg:q}"
        " {input.metrics} > {log} 2>&1"


rule figure:
    input:
        metrics=lambda wildcards: FIGURE_INPUTS[wildcards.figure],
    output:
        pdf="figures/{figure}.pdf",
        png=report(
            "figures/{figure}.png",
            caption="../report/figure.rst",
            **report_place("figure"),
        ),
        lineage=f"figures/{{figure}}.pdf{LINEAGE}",
    log:
        log_path("render", "figure_{figure}"),
    benchmark:
        bench_path("render", "figure_{figure}")
    wildcard_constraints:
        figure="|".join(FIGURE_INPUTS),
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        cfg=lambda wildcards: FIGURES[wildcards.figure][1],
        code=lambda wildcards: code_key("figure", FIGURES[wildcards.figure][2]),
    shell:
        "python -m swm figure {wildcards.figure} --out {output.pdf} --config {params.cfg:q}"
        " {input.metrics} > {log} 2>&1"


rule numbers:
    input:
        declarations=MACRO_DECLARATIONS,
        metrics=NUMBERS_INPUTS,
    output:
        tex="tables/numbers.tex",
        lineage=f"tables/numbers.tex{LINEAGE}",
    log:
        log_path("render", "numbers"),
    benchmark:
        bench_path("render", "numbers")
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        cfg=NUMBERS_CONFIG,
        code=code_param("numbers"),
    shell:
        "python -m swm numbers --macros {input.declarations} --out {output.tex} --config {params.cfg:q}"
        " {input.metrics} > {log} 2>&1"


# Wall time per replanning step: the numbers verb on the plan-time files alone, so that
# numbers.tex never depends on a measurement no rerun reproduces.
rule timing:
    input:
        declarations=MACRO_DECLARATIONS,
        metrics=TIMING_INPUTS,
    output:
        tex="tables/timing.tex",
        lineage=f"tables/timing.tex{LINEAGE}",
    log:
        log_path("render", "timing"),
    benchmark:
        bench_path("render", "timing")
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=code_param("numbers"),
    shell:
        "python -m swm numbers --macros {input.declarations} --out {output.tex} --config '{{}}'"
        " {input.metrics} > {log} 2>&1"


# each table's and figure's lineage file is named as a target of its own, so a lineage
# missing beside an artifact that exists is made
rule all_prediction:
    input:
        expand(
            "tables/{table}.tex{side}",
            table=[t for t in TABLE_INPUTS if t not in PLANNING_TABLES] + ["numbers"],
            side=["", LINEAGE],
        ),
        expand("figures/{figure}.pdf{side}", figure=FIGURE_INPUTS, side=["", LINEAGE]),
        expand("tables/comparison.tex{side}", side=["", LINEAGE]),


rule all_worldmodel:
    input:
        "tables/rollout.tex",
        "tables/transfer.tex",
        "figures/worldmodel.pdf",


rule all_planning:
    input:
        expand(
            "tables/{table}.tex{side}",
            table=[*PLANNING_TABLES, "timing"],
            side=["", LINEAGE],
        ),
