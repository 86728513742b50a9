# Read by every `snakemake` run in this directory, beside any --profile (Snakemake looks for
# profiles/default/ in the working directory and beside the Snakefile; `--workflow-profile
# none` turns it off). rerun-incomplete: a job that was running when Snakemake or the job
# was killed is run again, never taken as finished.
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
# Snakemake's job-rate limiter re-runs its scheduling pass once per timespan, and each
# finished job starts one more such chain of passes while other jobs wait for a core; a
# pass stats every input of every ready job. At the default of one second that pass becomes
# most of what Snakemake's own process does in a ten-seed build (benchmarks/README.md, "The
# scheduler's own CPU"). A timespan of minutes makes the passes rare and, with a count no
# run reaches, limits nothing; the Snakefile cancels the limiter's last timer at the end.
max-jobs-per-timespan: 100000/5m
