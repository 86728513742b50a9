# One training job per (model, N, seed).


rule train:
    input:
        train="data/N{n}/seed{seed}/train.parquet",
        val="data/N{n}/seed{seed}/val.parquet",
    output:
        model=checkpoint_path("{model}", "{n}", "{seed}"),
        curve="results/models/{model}/N{n}/seed{seed}/curve.json",
    log:
        log_path("train", "{model}_N{n}_seed{seed}"),
    benchmark:
        bench_path("train", "{model}_N{n}_seed{seed}")
    conda:
        CONDA_ENV
    threads: config["training"]["threads"]
    resources:
        mem_mb=2000,
        runtime=30,
    params:
        cfg=train_slice,
        code=lambda wildcards: code_key(
            "train", *training_modules(spec(wildcards.model))
        ),
    shell:
        "python -m swm train --n {wildcards.n} --seed {wildcards.seed} --name {wildcards.model}"
        " --config {params.cfg:q} --train {input.train} --val {input.val}"
        " --out {output.model} --curve {output.curve} > {log} 2>&1"
