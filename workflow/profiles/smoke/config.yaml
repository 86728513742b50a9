# The small DAG CI runs: `snakemake -c2 --profile workflow/profiles/smoke TARGET`
# (profiles/default/ adds its settings to every run, this one's too).
configfile: [config.yaml, workflow/profiles/smoke/study.yaml]
