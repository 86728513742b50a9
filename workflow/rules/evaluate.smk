# Evaluations of checkpoints on the configured split and subset.

EVAL_SPLIT = config["evaluation"]["split"]
EVAL_DATA = {"split": EVAL_SPLIT, "subset": config["evaluation"]["subset"]}
DEADBAND = {k: v for k, v in config["evaluation"]["deadband"].items() if k != "models"}


# metric kind (and the verb that writes it) -> its config slice and threads
EVALUATIONS = {
    "onestep": {"config": EVAL_DATA, "threads": 1},
    "efficiency": {"config": {"subset": EVAL_DATA["subset"]}, "threads": 1},
    "latency": {
        "config": {**config["evaluation"]["latency"], "subset": EVAL_DATA["subset"]},
        "threads": config["evaluation"]["latency"]["threads"],
    },
    "deadband": {"config": {**DEADBAND, **EVAL_DATA}, "threads": 1},
}


rule evaluate:
    input:
        model=checkpoint_path("{model}", "{n}", "{seed}"),
        data=f"data/N{{n}}/seed{{seed}}/{EVAL_SPLIT}.parquet",
    output:
        metric_path("{kind}", "{model}", "{n}", "{seed}"),
    log:
        log_path("{kind}", "{model}_N{n}_seed{seed}"),
    benchmark:
        bench_path("{kind}", "{model}_N{n}_seed{seed}")
    wildcard_constraints:
        kind="|".join(EVALUATIONS),
    conda:
        CONDA_ENV
    threads: lambda wildcards: EVALUATIONS[wildcards.kind]["threads"]
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        cfg=lambda wildcards: as_json(EVALUATIONS[wildcards.kind]["config"]),
        code=lambda wildcards: code_key(wildcards.kind, family(wildcards.model)),
    shell:
        "python -m swm {wildcards.kind} --checkpoint {input.model} --data {input.data} --seed {wildcards.seed}"
        " --config {params.cfg:q} --out {output} > {log} 2>&1"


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
