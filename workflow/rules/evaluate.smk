# Evaluations of checkpoints on the configured split's hard subset.

EVAL_SPLIT = config["evaluation"]["split"]


rule evaluate_onestep:
    input:
        model=checkpoint_path("{model}", "{n}", "{seed}"),
        data=f"data/N{{n}}/seed{{seed}}/{EVAL_SPLIT}.parquet",
        code=model_code("swm.eval.onestep"),
    output:
        metric_path("onestep", "{model}", "{n}", "{seed}"),
    log:
        log_path("onestep", "{model}_N{n}_seed{seed}"),
    benchmark:
        bench_path("onestep", "{model}_N{n}_seed{seed}")
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        cfg=as_json({"split": EVAL_SPLIT}),
    shell:
        "python -m swm evaluate --checkpoint {input.model} --data {input.data} --seed {wildcards.seed}"
        " --config {params.cfg:q} --out {output} > {log} 2>&1"


rule evaluate_efficiency:
    input:
        model=checkpoint_path("{model}", "{n}", "{seed}"),
        data=f"data/N{{n}}/seed{{seed}}/{EVAL_SPLIT}.parquet",
        code=model_code("swm.eval.efficiency"),
    output:
        metric_path("efficiency", "{model}", "{n}", "{seed}"),
    log:
        log_path("efficiency", "{model}_N{n}_seed{seed}"),
    benchmark:
        bench_path("efficiency", "{model}_N{n}_seed{seed}")
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        cfg=as_json({}),
    shell:
        "python -m swm efficiency --checkpoint {input.model} --data {input.data} --seed {wildcards.seed}"
        " --config {params.cfg:q} --out {output} > {log} 2>&1"


rule evaluate_latency:
    input:
        model=checkpoint_path("{model}", "{n}", "{seed}"),
        data=f"data/N{{n}}/seed{{seed}}/{EVAL_SPLIT}.parquet",
        code=model_code("swm.eval.latency"),
    output:
        metric_path("latency", "{model}", "{n}", "{seed}"),
    log:
        log_path("latency", "{model}_N{n}_seed{seed}"),
    benchmark:
        bench_path("latency", "{model}_N{n}_seed{seed}")
    conda:
        CONDA_ENV
    threads: config["evaluation"]["latency"]["threads"]
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        cfg=as_json(config["evaluation"]["latency"]),
    shell:
        "python -m swm latency --checkpoint {input.model} --data {input.data} --seed {wildcards.seed}"
        " --config {params.cfg:q} --out {output} > {log} 2>&1"


rule evaluate_deadband:
    input:
        model=checkpoint_path("{model}", "{n}", "{seed}"),
        data=f"data/N{{n}}/seed{{seed}}/{EVAL_SPLIT}.parquet",
        code=model_code("swm.eval.deadband"),
    output:
        metric_path("deadband", "{model}", "{n}", "{seed}"),
    log:
        log_path("deadband", "{model}_N{n}_seed{seed}"),
    benchmark:
        bench_path("deadband", "{model}_N{n}_seed{seed}")
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        cfg=as_json(
            {
                k: v
                for k, v in {
                    **config["evaluation"]["deadband"],
                    "split": EVAL_SPLIT,
                }.items()
                if k != "models"
            }
        ),
    shell:
        "python -m swm deadband --checkpoint {input.model} --data {input.data} --seed {wildcards.seed}"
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
