# Tables, figures and text macros, formatted from metric files only. What each reads and the
# settings it takes are its module's declaration (swm.render.outputs); the planning metric
# lists (PLANNING_METRICS, PLANTIME_METRICS, BESIDE_METRICS) come from plan.smk.

from swm.declared import DeclarationError, literal
from swm.errors import ArtifactError
from swm.reproduction import compare as comparison
from swm.render.lineage import SUFFIX as LINEAGE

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
TIMED_SETS = [
    n for n, (_, e) in swm_outputs.declared("macros").items() if e.get("timed")
]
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
MACRO_MODULES = sorted({declaring for _, _, declaring in MACRO_SETS.values()})


rule table:
    input:
        metrics=lambda wildcards: TABLE_INPUTS[wildcards.table],
    output:
        tex=report(
            "tables/{table}.tex", caption="../report/table.rst", category="Tables"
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
            "figures/{figure}.png", caption="../report/figure.rst", category="Figures"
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
        code=code_key("numbers", *MACRO_MODULES),
    shell:
        "python -m swm numbers --out {output.tex} --config {params.cfg:q} {input.metrics} > {log} 2>&1"


# Wall time per replanning step: the numbers verb on the plan-time files alone, so that
# numbers.tex never depends on a measurement no rerun reproduces.
rule timing:
    input:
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
        code=code_key("numbers"),  # plan-time files alone: no macro set's module is loaded
    shell:
        "python -m swm numbers --out {output.tex} --config '{{}}' {input.metrics} > {log} 2>&1"


# the (metric kind, model) pairs the paper reports numbers for, as far as this config trains
# them (planning rows: the planning metrics); rows naming a macro of numbers.tex read
# numbers.tex's inputs (compare.reads knows the rows' format)
PAPER = "workflow/reference/paper.yaml"
try:
    PAPER_CELLS, PAPER_MACROS = comparison.reads(
        comparison.read_paper(f"{workflow.basedir}/{PAPER}")
    )
except ArtifactError as err:
    sys.exit(f"error: {err}")
COMPARED = sorted(
    {
        path
        for kind, model in PAPER_CELLS
        if model in MODEL_NAMES and kind != "planning"
        for path in metrics(
            kind,
            [model],
            objects=config["ablation"]["objects"] if model in ABLATION else None,
        )
    }
    | (
        set(PLANNING_METRICS)
        if any(kind == "planning" for kind, _ in PAPER_CELLS)
        else set()
    )
    | (set(NUMBERS_INPUTS) if PAPER_MACROS else set())
)


rule compare:
    input:
        paper=PAPER,
        metrics=COMPARED,
    output:
        tex=report(
            "tables/comparison.tex", caption="../report/table.rst", category="Tables"
        ),
        lineage=f"tables/comparison.tex{LINEAGE}",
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
        cfg=as_json(
            {
                "seeds": config["seeds"],
                "objects": config["objects"],
                "fractions": FRACTIONS,
                "ablation": ABLATION,
            }
        ),
        code=code_key("compare"),
    shell:
        "python -m swm compare --paper {input.paper} --out {output.tex} --config {params.cfg:q}"
        " {input.metrics} > {log} 2>&1"


# The claims ledger: every claim checked on the metrics the claims verb declares it reads.
CLAIMS = "workflow/reference/claims.yaml"
try:
    CLAIMS_INPUTS = declared_inputs(
        swm_reads.resolve(
            literal("swm.reproduction.claims", "READS"),
            config,
            "swm.reproduction.claims.READS",
        )
    )
except (PipelineError, DeclarationError) as err:
    sys.exit(f"error: {err}")


rule claims:
    input:
        ledger=CLAIMS,
        paper=PAPER,
        metrics=CLAIMS_INPUTS,
    output:
        tex="tables/claims.tex",  # in the report as reports/claims.html and the PDF
        lineage=f"tables/claims.tex{LINEAGE}",
        json="results/claims.json",
    log:
        log_path("render", "claims"),
    benchmark:
        bench_path("render", "claims")
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        cfg=as_json(
            {
                "seeds": config["seeds"],
                "objects": config["objects"],
                "fractions": FRACTIONS,
                "ablation": ABLATION,
                "unmet_requirement": config["claims"]["unmet_requirement"],
            }
        ),
        code=code_key("claims"),
    shell:
        "python -m swm claims --ledger {input.ledger} --paper {input.paper} --json {output.json} --out {output.tex}"
        " --config {params.cfg:q} {input.metrics} > {log} 2>&1"


# The claims of wall time, judged apart on the timed metrics (their outputs are timed, swm.timed).
try:
    CLAIMS_TIMED_INPUTS = declared_inputs(
        swm_reads.resolve(
            literal("swm.reproduction.claims", "TIMED_READS"),
            config,
            "swm.reproduction.claims.TIMED_READS",
        )
    )
except (PipelineError, DeclarationError) as err:
    sys.exit(f"error: {err}")


use rule claims as claims_timed with:
    input:
        ledger=CLAIMS,
        paper=PAPER,
        metrics=CLAIMS_TIMED_INPUTS,
    output:
        tex="tables/claims_timed.tex",
        lineage=f"tables/claims_timed.tex{LINEAGE}",
        json="results/claims_timed.json",
    log:
        log_path("render", "claims_timed"),
    benchmark:
        bench_path("render", "claims_timed")
    params:
        cfg=as_json(
            {"seeds": config["seeds"], "objects": config["objects"], "timed": True}
        ),
        code=code_key("claims"),


# Every metric file a table, figure or macro reads: the checkpoints these name are the ones
# the study evaluates (evaluate.smk).
RENDERED_METRICS = sorted(
    {
        path
        for paths in [
            *TABLE_INPUTS.values(),
            *FIGURE_INPUTS.values(),
            NUMBERS_INPUTS,
            COMPARED,
            CLAIMS_INPUTS,
        ]
        for path in paths
    }
)
# a model of `models:` nothing reads is never trained: say so
_read = {metric_model(path) for path in RENDERED_METRICS}
for _name in swm_reads.unread_models(config, _read):
    print(
        f"warning: models.{_name} is trained by no target: no table or figure reads it"
        " (add it to a list of config tables, or to what a table reads: swm/render/outputs.py)",
        file=sys.stderr,
    )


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


# How sure each verdict is: the claims' own axes (seeds, the upright-box yaw) and the verdicts
# of reference builds (another MuJoCo version), each a dated file (swm/reproduction/robustness.py).
REFERENCE_BUILDS = sorted(
    str(p.relative_to(workflow.basedir))
    for p in Path(workflow.basedir, "workflow/reference/builds").glob("*.yaml")
)


rule robustness:
    input:
        claims="results/claims.json",
        references=REFERENCE_BUILDS,
    output:
        tex="tables/robustness.tex",
        json="results/robustness.json",
    log:
        log_path("render", "robustness"),
    benchmark:
        bench_path("render", "robustness")
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=code_key("robustness"),
    shell:
        "python -m swm robustness --claims {input.claims} --references {input.references}"
        " --out {output.tex} --json {output.json} --config '{{}}' > {log} 2>&1"


# The reproduction document: every declared table and figure in their order (a table or
# figure added to a module appears in it with no edit here), the comparison and the claims
# behind a front page, compiled with pdflatex; and the claims
# table as HTML, which the report's landing page shows (workflow/report/workflow.rst). The
# job gets the whole study config: its front page states the config's hash, seeds and N.
# The report's menu lists categories sorted by name (Snakemake 9.27's menu.js sorts them with
# localeCompare), so this one comes before "Figures" and "Tables".
REPORT_CATEGORY = "Claims and reproduction"
REPRODUCTION_DOCUMENTS = [f"tables/{t}.tex" for t in TABLE_INPUTS] + [
    f"figures/{f}.pdf" for f in FIGURE_INPUTS
]


rule reproduction:
    input:
        documents=REPRODUCTION_DOCUMENTS,
        comparison="tables/comparison.tex",
        claims="results/claims.json",
        claims_table="tables/claims.tex",
        claims_timed="tables/claims_timed.tex",
        robustness="results/robustness.json",
        robustness_table="tables/robustness.tex",
        macros=["tables/numbers.tex", "tables/timing.tex"],
    output:
        pdf=report(
            "reports/reproduction.pdf",
            caption="../report/reproduction.rst",
            category=REPORT_CATEGORY,
        ),
        tex="reports/reproduction.tex",
        html=report(
            "reports/claims.html",
            caption="../report/claims.rst",
            category=REPORT_CATEGORY,
        ),
    log:
        verb=log_path("render", "reproduction"),
        latex=log_path("render", "reproduction_pdflatex"),
    benchmark:
        bench_path("render", "reproduction")
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        cfg=as_json({"study": config}),
        code=code_key("reproduction"),
    shell:
        "python -m swm reproduction --out {output.pdf} --tex {output.tex} --html {output.html}"
        " --claims {input.claims} --claims-table {input.claims_table} --claims-timed {input.claims_timed}"
        " --comparison {input.comparison}"
        " --robustness {input.robustness} --robustness-table {input.robustness_table}"
        " --macros {input.macros} --latex-log {log.latex} --config {params.cfg:q}"
        " {input.documents} > {log.verb} 2>&1"


rule all_reports:
    input:
        rules.reproduction.output,
