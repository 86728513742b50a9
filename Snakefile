# Reproduction pipeline for "Modeling What Changes" (see README.md).
from snakemake.utils import min_version

min_version("9.0")


configfile: "config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/data.smk"
include: "workflow/rules/train.smk"
include: "workflow/rules/evaluate.smk"
include: "workflow/rules/plan.smk"
include: "workflow/rules/render.smk"
include: "workflow/rules/reproduction.smk"


rule all:
    default_target: True
    input:
        rules.all_data.input,
        rules.all_prediction.input,
        rules.all_evaluations.input,
        rules.all_planning.input,
        BESIDE_METRICS,
        rules.claims.output,
        rules.claims_timed.output,
        rules.all_reports.input,
