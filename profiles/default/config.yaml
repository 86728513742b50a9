# Read by every `snakemake` run in this directory, beside any --profile (Snakemake looks for
# profiles/default/ in the working directory and beside the Snakefile; `--workflow-profile
# none` turns it off). rerun-incomplete: a job that was running when Snakemake or the job
# was killed is run again, never taken as finished.
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
# A timespan of minutes for Snakemake's job-rate limiter, with a count no run reaches: at
# its default of one second its timers multiply with the finished jobs and the scheduling
# passes they run take Snakemake's own CPU (docs/architecture.md, "Interrupted runs, locks
# and bad input"); workflow/rules/common.smk cancels the last timer when a run ends.
max-jobs-per-timespan: 100000/5m
