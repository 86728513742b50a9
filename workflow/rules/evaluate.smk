# Evaluations of checkpoints on the configured split and subset.

EVAL_SPLIT = config["evaluation"]["split"]
EVAL_DATA = {"split": EVAL_SPLIT, "subset": config["evaluation"]["subset"]}
DEADBAND = {
    k: config["evaluation"]["deadband"][k] for k in ("tau_min", "tau_max", "per_decade")
}
THRESHOLDS = {k: config["labels"][k] for k in ("eps_xy", "eps_yaw")}


def diagnosis_data(n, seed):
    """The evaluation split, the train split (its input range) and the held-out episodes."""
    return [
        *split_data(n, seed),
        f"data/N{n}/seed{seed}/train.parquet",
        *heldout_data(n, seed),
    ]


# metric kind (and the verb that writes it) -> its config slice and the data files it reads
EVALUATIONS = {
    "onestep": {"config": EVAL_DATA, "data": split_data},
    "efficiency": {"config": {"subset": EVAL_DATA["subset"]}, "data": split_data},
    "latency": {
        "config": {**config["evaluation"]["latency"], "subset": EVAL_DATA["subset"]},
        "data": split_data,
    },
    "deadband": {"config": {**DEADBAND, **EVAL_DATA}, "data": split_data},
    "transfer": {"config": EVAL_DATA, "data": every_count},  # the test split of every N
    "rollout": {  # whole held-out trajectories
        "config": {**config["evaluation"]["rollout"], **THRESHOLDS, "subset": "all"},
        "data": heldout_data,
    },
    "diagnosis": {  # what the rollout error is made of (issue 18)
        "config": {
            **config["evaluation"]["rollout"],
            **THRESHOLDS,
            **EVAL_DATA,
            "table_half": config["env"]["table"]["half_size"][0],
            "train_subset": config["data"]["prediction"]["subset"],
        },
        "data": diagnosis_data,
    },
}


# One job per (model, N) evaluates every seed's checkpoint with every metric kind.
rule evaluate:
    input:
        models=per_seed(checkpoint_path("{model}", "{n}", "{seed}")),
        data=evaluation_data(EVALUATIONS),
    output:
        [
            per_seed(metric_path(kind, "{model}", "{n}", "{seed}"))
            for kind in EVALUATIONS
        ],
    log:
        log_path("evaluate", "{model}_N{n}"),
    benchmark:
        bench_path("evaluate", "{model}_N{n}")
    group:
        "evaluate"
    conda:
        CONDA_ENV
    threads: config["evaluation"]["latency"]["threads"]
    resources:
        mem_mb=2000,
        runtime=5,
    params:
        cfg=as_json({kind: e["config"] for kind, e in EVALUATIONS.items()}),  # compared for reruns
        code=lambda wildcards: code_key(tuple(EVALUATIONS), family(wildcards.model)),
        runs=lambda wildcards: invocations(
            (
                kind,
                {
                    "checkpoint": checkpoint_path(wildcards.model, wildcards.n, seed),
                    "data": e["data"](wildcards.n, seed),
                    "seed": seed,
                    "config": as_json(e["config"]),
                    "out": metric_path(kind, wildcards.model, wildcards.n, seed),
                },
            )
            for kind, e in EVALUATIONS.items()
            for seed in config["seeds"]
        ),
    shell:
        "python -m swm {params.runs} > {log} 2>&1"


QUALITATIVE = config["evaluation"]["qualitative"]


rule evaluate_qualitative:
    input:
        models=[checkpoint_path(m, "{n}", "{seed}") for m in QUALITATIVE["models"]],
        data=f"data/N{{n}}/seed{{seed}}/{EVAL_SPLIT}.parquet",
    output:
        "results/metrics/qualitative/N{n}/seed{seed}.json",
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
        cfg=as_json({**EVAL_DATA, "scenes": QUALITATIVE["scenes"]}),
        pairs=lambda wildcards, input: " ".join(
            f"{m}={path}" for m, path in zip(QUALITATIVE["models"], input.models)
        ),
        code=code_key(
            "qualitative", *sorted({family(m) for m in QUALITATIVE["models"]})
        ),
    shell:
        "python -m swm qualitative --data {input.data} --seed {wildcards.seed} --config {params.cfg:q}"
        " --out {output} {params.pairs} > {log} 2>&1"
