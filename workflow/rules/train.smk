# One training job per (model, data, block of seeds): it trains each seed of the block, one
# checkpoint each (swm.jobs.seed_blocks: adding a seed reruns only its block). ``data`` is
# N<n> (the prediction data of each seed) or planning (one data set, the seed varies only
# the training).

for _block, _seeds in SEED_BLOCKS.items():

    rule:
        name:
            block_rule("train", _block)
        input:
            train=training_files("train", _seeds),
            val=training_files("val", _seeds),
        output:
            models=per_seed(trained_path("{model}", "{data}", "{seed}"), _seeds),
            curves=per_seed(
                trained_path("{model}", "{data}", "{seed}", "curve.json"), _seeds
            ),
        log:
            log_path("train", block_log("{model}_{data}", _block)),
        benchmark:
            bench_path("train", block_log("{model}_{data}", _block))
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
            runs=lambda wildcards, input, output, seeds=_seeds: invocations(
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
                    seeds, input.train, input.val, output.models, output.curves
                )
            ),
        shell:
            "python -m swm {params.runs} > {log} 2>&1"
