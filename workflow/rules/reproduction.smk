# The reproduction: the paper's numbers against ours (compare), every claim's verdict (claims,
# and the claims of wall time apart), how sure each verdict is (robustness), and the one document
# of it all (reproduction). The tables, figures and macros they read are render.smk's.

from swm.errors import ArtifactError
from swm.reproduction import compare as comparison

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
        declarations=MACRO_DECLARATIONS,
        metrics=COMPARED,
    output:
        tex=report(
            "tables/comparison.tex",
            caption="../report/table.rst",
            category=REPORT_CATEGORY,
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
        code=code_param("compare"),
    shell:
        "python -m swm compare --paper {input.paper} --macros {input.declarations} --out {output.tex}"
        " --config {params.cfg:q}"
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
        declarations=MACRO_DECLARATIONS,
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
        code=code_param("claims"),
    shell:
        "python -m swm claims --ledger {input.ledger} --paper {input.paper} --macros {input.declarations}"
        " --json {output.json} --out {output.tex} --config {params.cfg:q} {input.metrics} > {log} 2>&1"


# The claims of wall time, judged apart on the timed metrics (their outputs are timed, swm.audit.timed).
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
        declarations=MACRO_DECLARATIONS,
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
        code=code_param("claims"),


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
        code=code_param("robustness"),
    shell:
        "python -m swm robustness --claims {input.claims} --references {input.references}"
        " --out {output.tex} --json {output.json} --config '{{}}' > {log} 2>&1"


# The forest plot of the claims of a number: ours, its interval, the paper's and the margin.
rule forest:
    input:
        claims="results/claims.json",
        parts=PARTS,
    output:
        pdf=report(
            "figures/forest.pdf",
            caption="../report/forest.rst",
            category=REPORT_CATEGORY,
        ),
        png="figures/forest.png",
    log:
        log_path("render", "forest"),
    benchmark:
        bench_path("render", "forest")
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=code_param("forest"),
    shell:
        "python -m swm forest --claims {input.claims} --parts {input.parts} --out {output.pdf} --config '{{}}'"
        " > {log} 2>&1"


# The robustness axes as a picture: every claim's verdict on each axis.
rule heatmap:
    input:
        robustness="results/robustness.json",
        parts=PARTS,
    output:
        pdf=report(
            "figures/robustness.pdf",
            caption="../report/heatmap.rst",
            category=REPORT_CATEGORY,
        ),
        png="figures/robustness.png",
    log:
        log_path("render", "heatmap"),
    benchmark:
        bench_path("render", "heatmap")
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=code_param("heatmap"),
    shell:
        "python -m swm heatmap --robustness {input.robustness} --parts {input.parts} --out {output.pdf}"
        " --config '{{}}' > {log} 2>&1"


# The reproduction document: page 1 (the central claims and the build), the verdicts at a
# glance, then a section per part of the paper (workflow/reference/parts.yaml: its claims, our
# tables beside the paper's numbers, its figures), compiled with pdflatex; a table or figure
# no part shows is set in a closing section. And the claims as HTML by part, which the
# report's landing page shows (workflow/report/workflow.rst). The job gets the whole study
# config: page 1 states its hash, seeds, N and episodes.
REPRODUCTION_DOCUMENTS = [f"tables/{t}.tex" for t in TABLE_INPUTS] + [
    f"figures/{f}.pdf" for f in FIGURE_INPUTS
]


rule reproduction:
    input:
        documents=REPRODUCTION_DOCUMENTS,
        parts=PARTS,
        paper=PAPER,
        comparison="tables/comparison.tex",
        claims="results/claims.json",
        claims_timed="results/claims_timed.json",
        forest="figures/forest.pdf",
        heatmap="figures/robustness.pdf",
        robustness="results/robustness.json",
        lock="requirements.lock",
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
        code=code_param("reproduction"),
    shell:
        "python -m swm reproduction --out {output.pdf} --tex {output.tex} --html {output.html}"
        " --parts {input.parts} --paper {input.paper} --claims {input.claims} --claims-timed {input.claims_timed}"
        " --forest {input.forest} --heatmap {input.heatmap} --comparison {input.comparison}"
        " --robustness {input.robustness} --lock {input.lock} --macros {input.macros}"
        " --latex-log {log.latex} --config {params.cfg:q} {input.documents} > {log.verb} 2>&1"


rule all_reports:
    input:
        rules.reproduction.output,


# Every metric file a table, figure, macro set, the comparison or the claims read: the
# checkpoints these name are the ones the study evaluates (evaluate.smk).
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
for _name in swm_config.unread_models(config, _read):
    print(
        f"warning: models.{_name} is trained by no target: no table or figure reads it"
        " (add it to a list of config tables, or to what a table reads: swm/results/outputs.py)",
        file=sys.stderr,
    )


# Every checkpoint the study evaluates (a table, figure or macro reads a metric of it) gets
# the paper's kinds, so each has a complete set, and the kinds of their own jobs that nothing
# reads yet (a kind just added); a kind of its own jobs that something reads is computed where
# it is read (the rollout diagnosis: sparse, noop and two variants of ~50 checkpoints); and the
# no-contact motion of every model condition of Table IV (evaluate.smk, evaluate_nocontact).
rule all_evaluations:
    input:
        lambda wildcards: [
            path
            for model, n in checkpoints_of(
                RENDERED_METRICS, [*BUNDLE_KINDS, *OWN_KINDS]
            )
            for kind in [
                *BUNDLE_KINDS,
                *(k for k in OWN_KINDS if not checkpoints_of(RENDERED_METRICS, [k])),
            ]
            for path in per_seed(metric_path(kind, model, n, "{seed}"))
        ]
        + nocontact_metrics(),
