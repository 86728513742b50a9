# Evaluations of checkpoints, one metric kind per module of swm/eval/ (common.smk METRICS).
#
# Which checkpoints are evaluated: every (model, N) whose metrics a table, figure or macro
# reads (reproduction.smk: RENDERED_METRICS, all_evaluations), by every metric kind with jobs per (model, N, block of
# seeds: swm.jobs.seed_blocks). The
# paper's kinds share one job per (model, N) (starting Python and torch costs more than
# their work); any other kind gets one of its own, so adding it reruns no evaluation that was.

BUNDLE_KINDS = [kind for kind, m in METRICS.items() if m["job"] == BUNDLE]
OWN_KINDS = [kind for kind, m in METRICS.items() if m["job"] == OWN_JOB]


for _block, _seeds in SEED_BLOCKS.items():

    rule:
        name:
            block_rule("evaluate", _block)
        input:
            models=per_seed(checkpoint_path("{model}", "{n}", "{seed}"), _seeds),
            data=evaluation_data(BUNDLE_KINDS, _seeds),
        output:
            [
                per_seed(metric_path(kind, "{model}", "{n}", "{seed}"), _seeds)
                for kind in BUNDLE_KINDS
            ],
        log:
            log_path("evaluate", block_log("{model}_N{n}", _block)),
        benchmark:
            bench_path("evaluate", block_log("{model}_N{n}", _block))
        group:
            "evaluate"
        conda:
            CONDA_ENV
        threads: config["evaluation"]["latency"]["threads"]
        resources:
            mem_mb=2000,
            runtime=5,
        params:
            cfg=as_json({kind: metric_slice(kind) for kind in BUNDLE_KINDS}),  # compared for reruns
            code=evaluation_code(BUNDLE_KINDS),
            runs=evaluation_runs(BUNDLE_KINDS, _seeds),
        shell:
            "python -m swm {params.runs} > {log} 2>&1"

    for _kind in OWN_KINDS:

        rule:
            name:
                block_rule(f"evaluate_{_kind}", _block)
            input:
                models=per_seed(checkpoint_path("{model}", "{n}", "{seed}"), _seeds),
                data=evaluation_data([_kind], _seeds),
            output:
                per_seed(metric_path(_kind, "{model}", "{n}", "{seed}"), _seeds),
            log:
                log_path(f"evaluate/{_kind}", block_log("{model}_N{n}", _block)),
            benchmark:
                bench_path(f"evaluate/{_kind}", block_log("{model}_N{n}", _block))
            group:
                "evaluate"
            conda:
                CONDA_ENV
            threads: 1
            resources:
                mem_mb=2000,
                runtime=5,
            params:
                cfg=as_json(metric_slice(_kind)),
                code=evaluation_code([_kind]),
                runs=evaluation_runs([_kind], _seeds),
            shell:
                "python -m swm {params.runs} > {log} 2>&1"


rule evaluate_qualitative:
    input:
        models=[checkpoint_path(m, "{n}", "{seed}") for m in QUALITATIVE["models"]],
        data=lambda wildcards: evaluation_files(
            "qualitative", wildcards.n, wildcards.seed
        ),
    output:
        qualitative_path("{n}", "{seed}"),
    log:
        log_path("qualitative", "N{n}_seed{seed}"),
    benchmark:
        bench_path("qualitative", "N{n}_seed{seed}")
    group:
        "evaluate"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        cfg=as_json(metric_slice("qualitative")),
        pairs=lambda wildcards, input: " ".join(
            f"{m}={path}" for m, path in zip(QUALITATIVE["models"], input.models)
        ),
        code=code_param(
            "qualitative", *sorted({family(m) for m in QUALITATIVE["models"]})
        ),
    shell:
        "python -m swm qualitative --data {input.data} --seed {wildcards.seed} --config {params.cfg:q}"
        " --out {output} {params.pairs} > {log} 2>&1"


# The box motion a planning model predicts on the states its planner visits where nothing
# touches a box (swm/eval/nocontact.py): one job per model condition and training seed, which
# replays that condition's recorded episodes (plan.smk's files) in the simulator. Every model
# condition can be built; the target (and all_evaluations) asks for Table IV's.
NOCONTACT = "nocontact"
NOCONTACT_CONDITIONS = {
    name: c
    for name, c in swm_config.planning_conditions(config).items()
    if swm_plan.condition_type(c).checkpoint
}


rule evaluate_nocontact:
    input:
        checkpoint=lambda wildcards: trained_path(
            NOCONTACT_CONDITIONS[wildcards.condition]["model"],
            NOCONTACT_CONDITIONS[wildcards.condition]["data"],
            wildcards.seed,
        ),
        episodes=lambda wildcards: planning_episodes(
            wildcards.condition, wildcards.seed
        ),
    output:
        metric_path(NOCONTACT, "{condition}", DATASETS["planning"]["n"], "{seed}"),
    log:
        log_path(f"evaluate/{NOCONTACT}", "{condition}_seed{seed}"),
    benchmark:
        bench_path(f"evaluate/{NOCONTACT}", "{condition}_seed{seed}")
    wildcard_constraints:
        condition="|".join(
            re.escape(c) for c in sorted(NOCONTACT_CONDITIONS, key=len, reverse=True)
        ),
    group:
        "evaluate"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=2000,
        runtime=60,  # it plays the condition's episodes again: as long as its plan jobs
    params:
        cfg=as_json(metric_slice(NOCONTACT)),
        code=lambda wildcards: code_key(
            NOCONTACT,
            swm_plan.controller_module(NOCONTACT_CONDITIONS[wildcards.condition]),
            family(NOCONTACT_CONDITIONS[wildcards.condition]["model"]),
        ),
    shell:
        "python -m swm nocontact --checkpoint {input.checkpoint} --episodes {input.episodes}"
        " --condition {wildcards.condition} --seed {wildcards.seed} --config {params.cfg:q}"
        " --out {output} > {log} 2>&1"


rule all_nocontact:
    input:
        lambda wildcards: nocontact_metrics(),


# a kind names a data source there is, and a job that is the bundle, its own or a rule above
try:
    check_jobs(METRICS, EVALUATION_DATA, [r.name for r in workflow.rules])
except DeclarationError as err:
    sys.exit(f"error: {err}")
