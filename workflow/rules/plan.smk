# Planning (SPEC §8): each condition plays the configured episodes, a slice of them per job,
# per training seed for model conditions (once for the others); `planstats` gathers a
# condition and seed's slices into its metric file and its (not reproducible) timing file.
from swm.plan import controller_module

PLANNING = config["planning"]
# Table IV's conditions, then those beside them (config planning.beside)
CONDITIONS = PLANNING["conditions"] | PLANNING.get("beside", {})
PLANNING_N = DATASETS["planning"]["n"]


wildcard_constraints:
    condition="|".join(sorted(CONDITIONS, key=len, reverse=True)),
    first=r"\d+",
    stop=r"\d+",


def planning_seeds(name):
    """Training seeds of a model condition; the others play once (the first seed)."""
    return config["seeds"] if "model" in CONDITIONS[name] else config["seeds"][:1]


SLICES = [
    (first, min(first + PLANNING["episodes_per_job"], PLANNING["episodes"]))
    for first in range(0, PLANNING["episodes"], PLANNING["episodes_per_job"])
]


def episode_path(condition, seed, first, stop):
    return f"results/planning/{condition}/seed{seed}/episodes{first}-{stop}.parquet"


def episode_timing_path(condition, seed, first, stop):
    """The wall times of choosing each action: apart, under a timed folder (swm.io.TIMED)."""
    return f"results/plantime/{condition}/seed{seed}/episodes{first}-{stop}.json"


def plan_checkpoint(wildcards):
    cond = CONDITIONS[wildcards.condition]
    if "model" not in cond:
        return []
    return [trained_path(cond["model"], cond["data"], wildcards.seed)]


def plan_slice(name):
    cond = CONDITIONS[name]
    planning = {k: PLANNING[k] for k in ("max_steps", "layout_seed")}
    if "policy" not in cond:
        planning |= {"cem": PLANNING["cem"], "cost": PLANNING["cost"]}
        planning |= {"warm_start": cond["warm_start"]} if "warm_start" in cond else {}
    if "planner" in cond:
        planning["oracle_threads"] = PLANNING["oracle_threads"]
    return {
        "n": PLANNING_N,
        "env": swm_config.env_for(config, PLANNING_N),
        "condition": cond,
        "planning": planning,
        **({"policies": config["policies"]} if "policy" in cond else {}),
    }


def plan_code(name):
    cond = CONDITIONS[name]
    by_name = [controller_module(cond)]
    if "model" in cond:
        by_name.append(family(cond["model"]))
    return code_key("plan", *by_name)


def plan_threads(name):
    return PLANNING["oracle_threads"] if "planner" in CONDITIONS[name] else 1


rule plan:
    input:
        plan_checkpoint,
    output:
        episodes=episode_path("{condition}", "{seed}", "{first}", "{stop}"),
        timing=episode_timing_path("{condition}", "{seed}", "{first}", "{stop}"),
    log:
        log_path("plan", "{condition}_seed{seed}_{first}-{stop}"),
    benchmark:
        bench_path("plan", "{condition}_seed{seed}_{first}-{stop}")
    group:
        "plan"
    conda:
        CONDA_ENV
    threads: lambda wildcards: plan_threads(wildcards.condition)
    resources:
        mem_mb=2000,
        runtime=60,
    params:
        cfg=lambda wildcards: as_json(plan_slice(wildcards.condition)),
        code=lambda wildcards: plan_code(wildcards.condition),
        checkpoint=lambda wildcards, input: (
            f"--checkpoint {input[0]}" if len(input) else ""
        ),
    shell:
        "python -m swm plan --condition {wildcards.condition} --seed {wildcards.seed}"
        " --episodes {wildcards.first} {wildcards.stop} {params.checkpoint} --config {params.cfg:q}"
        " --out {output.episodes} --timing {output.timing} > {log} 2>&1"


def planning_metric(kind, condition, seed):
    return metric_path(kind, condition, PLANNING_N, seed)


rule planstats:
    input:
        episodes=[episode_path("{condition}", "{seed}", *s) for s in SLICES],
        timing=[episode_timing_path("{condition}", "{seed}", *s) for s in SLICES],
    output:
        metrics=planning_metric("planning", "{condition}", "{seed}"),
        timing=planning_metric("plantime", "{condition}", "{seed}"),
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
                "threads": plan_threads(wildcards.condition),
            }
        ),
        code=code_key("planstats"),
        n=PLANNING_N,
    shell:
        "python -m swm planstats --episodes {input.episodes} --timing {input.timing}"
        " --condition {wildcards.condition} --n {params.n} --seed {wildcards.seed}"
        " --config {params.cfg:q} --out {output.metrics} --out-timing {output.timing} > {log} 2>&1"


PLANNING_METRICS = [
    planning_metric("planning", c, s)
    for c in PLANNING["conditions"]
    for s in planning_seeds(c)
]
PLANTIME_METRICS = [
    planning_metric("plantime", c, s)
    for c in PLANNING["conditions"]
    for s in planning_seeds(c)
]
# the conditions beside Table IV's (config planning.beside): metric files no table reads yet
BESIDE_METRICS = [
    planning_metric(kind, c, s)
    for kind in ("planning", "plantime")
    for c in PLANNING.get("beside", {})
    for s in planning_seeds(c)
]


rule all_planning_runs:
    input:
        PLANNING_METRICS,
        PLANTIME_METRICS,
        BESIDE_METRICS,
