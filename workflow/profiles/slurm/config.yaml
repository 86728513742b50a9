# Snakemake on a Slurm cluster: `snakemake --profile workflow/profiles/slurm TARGET`.
# Needs the executor plugin, which install.sh installs from requirements.lock. Each rule's threads become
# --cpus-per-task and its mem_mb and runtime (minutes) --mem and --time.
executor: slurm
jobs: 100  # Slurm jobs queued or running at once
latency-wait: 60  # seconds to wait for a job's outputs to appear on a shared filesystem
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
# The plugin's first status check comes 40 s after a submission by default, which a job of
# a few seconds spends waiting; check after 2 s, then every 5 s.
slurm-init-seconds-before-status-checks: 2
seconds-between-status-checks: 5
slurm-logdir: logs/slurm  # one log per Slurm job: logs/slurm/<rule>/<wildcards>/<job id>.log
slurm-keep-successful-logs: true
# Short jobs share Slurm jobs (the rules' `group:`): training and evaluation jobs (seconds
# each, benchmarks/README.md) eight to a submission, all render jobs in one.
group-components:
  train: 8
  evaluate: 8
  plan: 4  # planning episode slices (a learned condition's slice takes tens of seconds)
  render: 100
# A shared submission runs its jobs one at a time (the plugin's jobstep starts them with
# `--jobs 1`), but Snakemake sizes it for as many of its jobs as fit side by side in
# `cores` and in the memory below (memory counts per submission, cores across all at
# once). With the largest job's memory as that pool, no two training, evaluation or
# planning jobs fit side by side: their submissions ask for one job's cores, and a
# two-core node runs two of them at once. Render jobs (500 MB) still fit two to a layer,
# so the render submission, which comes last, asks for two cores. (A custom resource of
# one slot per submission would size every submission to one job, but the jobstep sizes
# the submission again without it and then asks srun for more cores than it was given.)
cores: 2
resources:
  mem_mb: 2000  # the largest job's (evaluation, planning)
# The one thing to set for a site: without these, jobs go to the cluster's default
# partition (sinfo's `*`) and the account Slurm gives the user by default.
# default-resources:
#   slurm_partition: "'PARTITION'"
#   slurm_account: "'ACCOUNT'"
