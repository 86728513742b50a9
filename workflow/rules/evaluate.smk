# Evaluations of checkpoints on the configured split's hard subset.

EVAL_SPLIT = config["evaluation"]["split"]


# metric kind -> (verb module, its config slice, threads); the verb is named like the kind
EVALUATIONS = {
    "onestep": ("swm.eval.onestep", {"split": EVAL_SPLIT}, 1),
    "efficiency": ("swm.eval.efficiency", {}, 1),
    "latency": (
        "swm.eval.latency",
        config["evaluation"]["latency"],
        config["evaluation"]["latency"]["threads"],
    ),
    "deadband": (
        "swm.eval.deadband",
        {
            **{
                k: v
                for k, v in config["evaluation"]["deadband"].items()
                if k != "models"
            },
            "split": EVAL_SPLIT,
        },
        1,
    ),
}


rule evaluate:
    input:
        model=checkpoint_path("{model}", "{n}", "{seed}"),
        data=f"data/N{{n}}/seed{{seed}}/{EVAL_SPLIT}.parquet",
        code=lambda w: code(EVALUATIONS[w.kind][0], *family_modules(w.model)),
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
    threads: lambda w: EVALUATIONS[w.kind][2]
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        cfg=lambda w: as_json(EVALUATIONS[w.kind][1]),
    shell:
        "python -m swm {wildcards.kind} --checkpoint {input.model} --data {input.data} --seed {wildcards.seed}"
        " --config {params.cfg:q} --out {output} > {log} 2>&1"


QUALITATIVE = config["evaluation"]["qualitative"]


rule evaluate_qualitative:
    input:
        models=[checkpoint_path(m, "{n}", "{seed}") for m in QUALITATIVE["models"]],
        data=f"data/N{{n}}/seed{{seed}}/{EVAL_SPLIT}.parquet",
        code=code(
            "swm.eval.qualitative",
            *[module for m in QUALITATIVE["models"] for module in family_modules(m)],
        ),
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
        cfg=as_json({"split": EVAL_SPLIT, "scenes": QUALITATIVE["scenes"]}),
        pairs=lambda wildcards, input: " ".join(
            f"{m}={path}" for m, path in zip(QUALITATIVE["models"], input.models)
        ),
    shell:
        "python -m swm qualitative --data {input.data} --seed {wildcards.seed} --config {params.cfg:q}"
        " --out {output} {params.pairs} > {log} 2>&1"
