# One training job per (model, N): it trains every seed, one checkpoint each.


rule train:
    input:
        train=per_seed("data/N{n}/seed{seed}/train.parquet"),
        val=per_seed("data/N{n}/seed{seed}/val.parquet"),
    output:
        models=per_seed(checkpoint_path("{model}", "{n}", "{seed}")),
        curves=per_seed("results/models/{model}/N{n}/seed{seed}/curve.json"),
    log:
        log_path("train", "{model}_N{n}"),
    benchmark:
        bench_path("train", "{model}_N{n}")
    conda:
        CONDA_ENV
    threads: config["training"]["threads"]
    resources:
        mem_mb=1500,
        runtime=5,
    params:
        cfg=train_slice,  # the params Snakemake compares for reruns: runs depends on input/output
        code=lambda wildcards: code_key(
            "train", *training_modules(spec(wildcards.model))
        ),
        runs=lambda wildcards, input, output: invocations(
            (
                "train",
                {
                    "n": wildcards.n,
                    "seed": seed,
                    "name": wildcards.model,
                    "config": train_slice(wildcards),
                    "train": train,
                    "val": val,
                    "out": model,
                    "curve": curve,
                },
            )
            for seed, train, val, model, curve in zip(
                config["seeds"], input.train, input.val, output.models, output.curves
            )
        ),
    shell:
        "python -m swm {params.runs} > {log} 2>&1"
