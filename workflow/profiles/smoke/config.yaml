# The small DAG CI runs: `snakemake -c2 --profile workflow/profiles/smoke TARGET`.
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
configfile: [config.yaml, workflow/profiles/smoke/study.yaml]
