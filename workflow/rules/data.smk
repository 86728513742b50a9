# Simulation and splits of every data set (swm.config.datasets): per (N, seed) prediction
# data, per N held-out trajectories, one planning data set.


rule generate:
    output:
        "data/{dataset}/episodes.parquet",
    log:
        log_path("generate", "{dataset}"),
    benchmark:
        bench_path("generate", "{dataset}")
    priority: PRIORITY["generate"]
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        n=lambda wildcards: DATASETS[wildcards.dataset]["n"],
        cfg=generation_slice,
        code=code_param("generate"),
    shell:
        "python -m swm generate --n {params.n} --config {params.cfg:q} --out {output} > {log} 2>&1"


rule split:
    input:
        episodes="data/{dataset}/episodes.parquet",
    output:
        train="data/{dataset}/train.parquet",
        val="data/{dataset}/val.parquet",
        test="data/{dataset}/test.parquet",
        meta="data/{dataset}/split.json",
    log:
        log_path("split", "{dataset}"),
    benchmark:
        bench_path("split", "{dataset}")
    wildcard_constraints:
        dataset="|".join(re.escape(name) for name in SPLIT_DATASETS),
    priority: PRIORITY["split"]
    conda:
        CONDA_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        seed=lambda wildcards: DATASETS[wildcards.dataset]["split_seed"],
        cfg=split_slice(),
        code=code_param("split"),
    shell:
        "python -m swm split {input.episodes} --seed {params.seed} --config {params.cfg:q}"
        " --train {output.train} --val {output.val} --test {output.test} --meta {output.meta} > {log} 2>&1"


# Every data file, so a run after deleting one (a split file, say) makes it again, and
# then what was made from it; Snakemake would not remake an intermediate no target names.
rule all_data:
    input:
        [
            f"data/{name}/{file}"
            for name in DATASETS
            for file in ["episodes.parquet"]
            + (
                ["train.parquet", "val.parquet", "test.parquet", "split.json"]
                if name in SPLIT_DATASETS
                else []
            )
        ],
