# Read by every `snakemake` run in this directory, beside any --profile (Snakemake looks for
# profiles/default/ in the working directory and beside the Snakefile; `--workflow-profile
# none` turns it off). rerun-incomplete: a job that was running when Snakemake or the job
# was killed is run again, never taken as finished.
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
# Snakemake's job-rate limiter (default 100/1s) re-runs its scheduling pass once per
# timespan, and every finished job starts one more such chain of passes while jobs wait
# for a core; each pass stats every input of every ready job. On two cores with a hundred
# ready jobs that takes the scheduler to half a core (benchmarks/README.md, "Snakemake's
# own CPU"). Ten seconds makes the passes ten times rarer; a run ends up to that much later.
max-jobs-per-timespan: 100/10s
