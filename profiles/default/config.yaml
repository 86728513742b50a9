# Read by every `snakemake` run in this directory, beside any --profile (Snakemake looks for
# profiles/default/ in the working directory and beside the Snakefile; `--workflow-profile
# none` turns it off). rerun-incomplete: a job that was running when Snakemake or the job
# was killed is run again, never taken as finished.
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
