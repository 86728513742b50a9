# Tables, figures and text macros, formatted from metric files only.

import yaml

from swm.render.registry import LADDER, ROLLOUT, TRANSFER

ABLATION = list(swm_config.ablation_names(config))

TABLE_INPUTS = {
    "headline": metrics("onestep", ["sparse", "dense"])
    + metrics("efficiency", ["sparse", "dense"]),
    "ladder": metrics("onestep", LADDER),
    "efficiency": metrics("efficiency", ["sparse", "dense"])
    + metrics("latency", ["sparse", "dense"]),
    "ablation": metrics("onestep", ABLATION, objects=config["ablation"]["objects"]),
    "matched": metrics("onestep", ["sparse", "dense_matched"]),
    "oraclegate": metrics("onestep", ["sparse", "noop"]),
    "rollout": metrics("rollout", ROLLOUT),
    "transfer": metrics("transfer", TRANSFER),
}

# Every deterministic metric the tables use, and the oc rungs' parameter counts (the text
# quotes how closely they match sparse); latency stays out so the macros reproduce bytewise.
# the sample-efficiency series: base model and train-episode fraction of each model name
FRACTIONS = swm_config.fraction_names(config)
NUMBERS_INPUTS = sorted(
    {p for paths in TABLE_INPUTS.values() for p in paths if "/latency/" not in p}
    | set(metrics("efficiency", ["oc_abs", "oc_res"]))
    | set(metrics("onestep", list(FRACTIONS)))
)

FIGURE_INPUTS = {
    "qualitative": [
        "results/metrics/qualitative/N{n}/seed{seed}.json".format(**QUALITATIVE)
    ],
    "deadband": metrics("deadband", config["evaluation"]["deadband"]["models"])
    + metrics("onestep", ["sparse"]),
    "worldmodel": metrics("rollout", ROLLOUT)
    + metrics("transfer", TRANSFER)
    + metrics(
        "onestep",
        sorted({*FRACTIONS, *(base for base, _ in FRACTIONS.values())}),
    ),
}

FIGURE_CONFIG = as_json(
    {
        "box_half_size": config["env"]["box"]["half_size"],
        "table_half": config["env"]["table"]["half_size"][0],
        "fractions": FRACTIONS,
    }
)


rule table:
    input:
        metrics=lambda wildcards: TABLE_INPUTS[wildcards.table],
    output:
        report("tables/{table}.tex", caption="../report/table.rst", category="Tables"),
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
        code=code_key("table"),
    shell:
        "python -m swm table {wildcards.table} --out {output} --config '{{}}' {input.metrics} > {log} 2>&1"


rule figure:
    input:
        metrics=lambda wildcards: FIGURE_INPUTS[wildcards.figure],
    output:
        pdf="figures/{figure}.pdf",
        png=report(
            "figures/{figure}.png", caption="../report/figure.rst", category="Figures"
        ),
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
        cfg=FIGURE_CONFIG,
        code=code_key("figure"),
    shell:
        "python -m swm figure {wildcards.figure} --out {output.pdf} --config {params.cfg:q}"
        " {input.metrics} > {log} 2>&1"


rule numbers:
    input:
        metrics=NUMBERS_INPUTS,
    output:
        "tables/numbers.tex",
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
        cfg=as_json({"objects": config["objects"], "fractions": FRACTIONS}),
        code=code_key("numbers"),
    shell:
        "python -m swm numbers --out {output} --config {params.cfg:q} {input.metrics} > {log} 2>&1"


# the (metric kind, model) pairs the paper reports numbers for, as far as this config trains them
PAPER = "workflow/reference/paper.yaml"
with open(f"{workflow.basedir}/{PAPER}") as _paper:
    PAPER_CELLS = {
        (t.get("kind", "onestep"), row["model"])
        for t in yaml.safe_load(_paper)
        for row in t["rows"]
    }
COMPARED = [
    path
    for kind, model in sorted(PAPER_CELLS)
    if model in MODEL_NAMES
    for path in metrics(
        kind,
        [model],
        objects=config["ablation"]["objects"] if model in ABLATION else None,
    )
]


rule compare:
    input:
        paper=PAPER,
        metrics=COMPARED,
    output:
        report(
            "tables/comparison.tex", caption="../report/table.rst", category="Tables"
        ),
    log:
        log_path("render", "compare"),
    benchmark:
        bench_path("render", "compare")
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        cfg=as_json({"seeds": config["seeds"]}),
        code=code_key("compare"),
    shell:
        "python -m swm compare --paper {input.paper} --out {output} --config {params.cfg:q}"
        " {input.metrics} > {log} 2>&1"


rule all_prediction:
    input:
        expand("tables/{table}.tex", table=TABLE_INPUTS),
        expand("figures/{figure}.pdf", figure=FIGURE_INPUTS),
        "tables/numbers.tex",
        "tables/comparison.tex",


rule all_worldmodel:
    input:
        "tables/rollout.tex",
        "tables/transfer.tex",
        "figures/worldmodel.pdf",
