# One training job per (model, data): it trains every seed, one checkpoint each. ``data`` is
# N<n> (the prediction data of each seed) or planning (one data set, the seed varies only
# the training).


rule train:
    input:
        train=training_files("train"),
        val=training_files("val"),
    output:
        models=per_seed(trained_path("{model}", "{data}", "{seed}")),
        curves=per_seed(trained_path("{model}", "{data}", "{seed}", "curve.json")),
    log:
        log_path("train", "{model}_{data}"),
    benchmark:
        bench_path("train", "{model}_{data}")
    wildcard_constraints:
        data=r"N\d+|planning",
    priority: PRIORITY["train"]
    group:
        "train"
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
                    "n": training_count(wildcards.data),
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
