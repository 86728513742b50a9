# Simulation and splits: per (N, seed) prediction data, per N held-out trajectories,
# one planning data set.


rule generate_prediction:
    input:
        code=verb_code("swm.data.generate"),
    output:
        "data/N{n}/seed{seed}/episodes.parquet",
    log:
        log_path("generate", "N{n}_seed{seed}"),
    benchmark:
        bench_path("generate", "N{n}_seed{seed}")
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    params:
        cfg=prediction_streams,
    shell:
        "python -m swm generate --n {wildcards.n} --config {params.cfg:q} --out {output} > {log} 2>&1"


rule generate_heldout:
    input:
        code=verb_code("swm.data.generate"),
    output:
        "data/heldout/N{n}/episodes.parquet",
    log:
        log_path("generate", "heldout_N{n}"),
    benchmark:
        bench_path("generate", "heldout_N{n}")
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    params:
        cfg=heldout_streams,
    shell:
        "python -m swm generate --n {wildcards.n} --config {params.cfg:q} --out {output} > {log} 2>&1"


rule generate_planning:
    input:
        code=verb_code("swm.data.generate"),
    output:
        "data/planning/episodes.parquet",
    log:
        log_path("generate", "planning"),
    benchmark:
        bench_path("generate", "planning")
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    params:
        n=config["data"]["planning"]["n"],
        cfg=planning_streams,
    shell:
        "python -m swm generate --n {params.n} --config {params.cfg:q} --out {output} > {log} 2>&1"


rule split_prediction:
    input:
        episodes="data/N{n}/seed{seed}/episodes.parquet",
        code=verb_code("swm.data.split"),
    output:
        train="data/N{n}/seed{seed}/train.parquet",
        val="data/N{n}/seed{seed}/val.parquet",
        test="data/N{n}/seed{seed}/test.parquet",
        meta="data/N{n}/seed{seed}/split.json",
    log:
        log_path("split", "N{n}_seed{seed}"),
    benchmark:
        bench_path("split", "N{n}_seed{seed}")
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        cfg=split_slice(),
    shell:
        "python -m swm split {input.episodes} --seed {wildcards.seed} --config {params.cfg:q}"
        " --train {output.train} --val {output.val} --test {output.test} --meta {output.meta} > {log} 2>&1"


rule split_planning:
    input:
        episodes="data/planning/episodes.parquet",
        code=verb_code("swm.data.split"),
    output:
        train="data/planning/train.parquet",
        val="data/planning/val.parquet",
        test="data/planning/test.parquet",
        meta="data/planning/split.json",
    log:
        log_path("split", "planning"),
    benchmark:
        bench_path("split", "planning")
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        seed=config["data"]["planning"]["split_seed"],
        cfg=split_slice(),
    shell:
        "python -m swm split {input.episodes} --seed {params.seed} --config {params.cfg:q}"
        " --train {output.train} --val {output.val} --test {output.test} --meta {output.meta} > {log} 2>&1"


rule all_data:
    input:
        expand(
            "data/N{n}/seed{seed}/split.json",
            n=config["objects"],
            seed=config["seeds"],
        ),
        expand("data/heldout/N{n}/episodes.parquet", n=config["objects"]),
        "data/planning/split.json",
