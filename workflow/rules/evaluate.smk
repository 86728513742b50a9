# Evaluations of checkpoints on the configured split and subset.

EVAL_SPLIT = config["evaluation"]["split"]
EVAL_DATA = {"split": EVAL_SPLIT, "subset": config["evaluation"]["subset"]}
DEADBAND = {k: v for k, v in config["evaluation"]["deadband"].items() if k != "models"}


# metric kind (and the verb that writes it) -> its config slice; every checkpoint gets each
EVALUATIONS = {
    "onestep": EVAL_DATA,
    "efficiency": {"subset": EVAL_DATA["subset"]},
    "latency": {**config["evaluation"]["latency"], "subset": EVAL_DATA["subset"]},
    "deadband": {**DEADBAND, **EVAL_DATA},
}


# One job per (model, N) evaluates every seed's checkpoint with every metric kind.
rule evaluate:
    input:
        models=per_seed(checkpoint_path("{model}", "{n}", "{seed}")),
        data=per_seed(f"data/N{{n}}/seed{{seed}}/{EVAL_SPLIT}.parquet"),
    output:
        [
            per_seed(metric_path(kind, "{model}", "{n}", "{seed}"))
            for kind in EVALUATIONS
        ],
    log:
        log_path("evaluate", "{model}_N{n}"),
    benchmark:
        bench_path("evaluate", "{model}_N{n}")
    conda:
        CONDA_ENV
    threads: config["evaluation"]["latency"]["threads"]
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        cfg=as_json(EVALUATIONS),  # compared for reruns (runs depends on input)
        code=lambda wildcards: code_key(tuple(EVALUATIONS), family(wildcards.model)),
        runs=lambda wildcards, input: invocations(
            (
                kind,
                {
                    "checkpoint": model,
                    "data": data,
                    "seed": seed,
                    "config": as_json(cfg),
                    "out": metric_path(kind, wildcards.model, wildcards.n, seed),
                },
            )
            for kind, cfg in EVALUATIONS.items()
            for seed, model, data in zip(config["seeds"], input.models, input.data)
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
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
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
