# Planning (docs/definitions.md#planning): each condition plays the configured episodes, a slice of them per job,
# per training seed for the conditions that depend on it (once, at the first seed, for the
# others: swm.plan.perseed); `planstats` gathers a condition and seed's slices into its metric
# file and its (not reproducible) timing file. What a condition's jobs take follows from its
# type (swm.plan.TYPES, declared by its module). The conditions, their seeds and slices:
# common.smk.
CONDITION_TYPES = {name: swm_plan.condition_type(c) for name, c in CONDITIONS.items()}
PLAN_THREADS = {name: swm_plan.threads(PLANNING, c) for name, c in CONDITIONS.items()}
PLAN_PRIORITY = {
    name: PRIORITY["plan"].get(c["type"], 0) for name, c in CONDITIONS.items()
}
# the checkpoint a condition plans on, per training seed (types that declare `checkpoint`)
PLAN_CHECKPOINTS = {
    name: trained_path(c["model"], c["data"], "{seed}")
    for name, c in CONDITIONS.items()
    if CONDITION_TYPES[name].checkpoint
}
# the modules a `plan` job loads by name: its type's, and the family of the model it plans on
PLAN_CODE = {
    name: (
        "plan",
        CONDITION_TYPES[name].module,
        *([family(c["model"])] if CONDITION_TYPES[name].checkpoint else []),
    )
    for name, c in CONDITIONS.items()
}


wildcard_constraints:
    condition="|".join(re.escape(c) for c in sorted(CONDITIONS, key=len, reverse=True)),
    first=r"\d+",
    stop=r"\d+",


# the wall times of choosing each action: apart, under a folder of their own (no rerun reproduces them)
EPISODE_TIMES = "results/plantime/{condition}/seed{seed}/episodes{first}-{stop}.json"


rule plan:
    input:
        lambda wildcards: expand(
            PLAN_CHECKPOINTS.get(wildcards.condition, []), seed=wildcards.seed
        ),
    output:
        episodes=EPISODES,
        timing=EPISODE_TIMES,
    log:
        log_path("plan", "{condition}_seed{seed}_{first}-{stop}"),
    benchmark:
        bench_path("plan", "{condition}_seed{seed}_{first}-{stop}")
    priority: lambda wildcards: PLAN_PRIORITY[wildcards.condition]
    group:
        "plan"
    conda:
        CONDA_ENV
    threads: lambda wildcards: PLAN_THREADS[wildcards.condition]
    resources:
        mem_mb=2000,
        runtime=60,
    params:
        cfg=lambda wildcards: as_json(
            swm_config.plan_slice(config, wildcards.condition)
        ),
        code=lambda wildcards: code_key(*PLAN_CODE[wildcards.condition]),
        checkpoint=lambda wildcards, input: (
            f"--checkpoint {input[0]}" if len(input) else ""
        ),
    shell:
        "python -m swm plan --condition {wildcards.condition} --seed {wildcards.seed}"
        " --episodes {wildcards.first} {wildcards.stop} {params.checkpoint} --config {params.cfg:q}"
        " --out {output.episodes} --timing {output.timing} > {log} 2>&1"


rule planstats:
    input:
        episodes=per_slice(EPISODES, SLICES),
        timing=per_slice(EPISODE_TIMES, SLICES),
    output:
        metrics=metric_path("planning", "{condition}", PLANNING_N, "{seed}"),
        timing=metric_path("plantime", "{condition}", PLANNING_N, "{seed}"),
    log:
        log_path("planstats", "{condition}_seed{seed}"),
    benchmark:
        bench_path("planstats", "{condition}_seed{seed}")
    group:
        "render"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        cfg=lambda wildcards: as_json(
            {
                "condition": CONDITIONS[wildcards.condition],
                "threads": PLAN_THREADS[wildcards.condition],
            }
        ),
        code=code_param("planstats"),
        n=PLANNING_N,
    shell:
        "python -m swm planstats --episodes {input.episodes} --timing {input.timing}"
        " --condition {wildcards.condition} --n {params.n} --seed {wildcards.seed}"
        " --config {params.cfg:q} --out {output.metrics} --out-timing {output.timing} > {log} 2>&1"


PLANNING_METRICS = [
    metric_path("planning", c, PLANNING_N, s)
    for c in PLANNING["conditions"]
    for s in PLANNING_SEEDS[c]
]
PLANTIME_METRICS = [
    metric_path("plantime", c, PLANNING_N, s)
    for c in PLANNING["conditions"]
    for s in PLANNING_SEEDS[c]
]
# the conditions beside Table IV's (config planning.beside): metric files no table reads yet
BESIDE_METRICS = [
    metric_path(kind, c, PLANNING_N, s)
    for kind in ("planning", "plantime")
    for c in PLANNING.get("beside", {})
    for s in PLANNING_SEEDS[c]
]


rule all_planning_runs:
    input:
        PLANNING_METRICS,
        PLANTIME_METRICS,
        BESIDE_METRICS,
