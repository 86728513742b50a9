#!/usr/bin/env bash
# CI's Slurm stage, after the tests: the smoke DAG through workflow/profiles/slurm on a real
# single-node cluster with accounting (.ci/slurm-cluster.sh), checked against a local run:
#   - every artifact is byte-identical to the local run's (timed ones aside, swm/audit/timed.py:
#     latency and plan time, the measurements that differ run to run);
#   - sacct lists every submission with its rule, resources and exit code, all COMPLETED;
#   - `swm audit --all --recompute` finds the Slurm-built tree's provenance and numbers clean;
#   - a corrupted checkpoint is named by the audit, makes its job fail, reported FAILED, and
#     Snakemake exit non-zero; after the fix a rerun completes with the same bytes, clean.
# The daemons are stopped by their pids whatever happens (EXIT trap); each run is guarded by
# a hard timeout. Needs root and Debian (apt-get). Usage: .ci/slurm.sh
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
scratch=$(mktemp -d /tmp/swm-slurm.XXXXXX)
chmod 755 "$scratch"  # the daemons' users (munge, mysql) reach their directories through it
export PATH=$root/.venv/bin:$PATH  # the rules call `python -m swm`
umask 022
SMOKE_CONFIG=(--configfile config.yaml workflow/profiles/smoke/study.yaml)
HARD_LIMIT=1800  # seconds for one Snakemake run, then SIGKILL (a hung executor ignores TERM): a guard
# against a hang, about twice what the smoke DAG takes under Slurm here

say() { echo "slurm-stage: $*"; }
fail() { echo "slurm-stage: FAILED: $*" >&2; exit 1; }
now() { date +%s.%N; }
since() { awk -v a="$(now)" -v b="$1" 'BEGIN { printf "%.1f", a - b }'; }

teardown() {
    local rc=$? t
    t=$(now)
    scancel -u "$(id -un)" 2>/dev/null || true  # jobs a killed run left behind
    .ci/slurm-cluster.sh down "$scratch/cluster" || rc=1
    say "teardown: $(since "$t") s"
    [ $rc -eq 0 ] && rm -rf "$scratch" || say "scratch kept for inspection: $scratch"
    exit $rc
}

copy_project() {  # the files a run needs, as the tests copy them (swm.golden.PROJECT_FILES)
    mkdir -p "$1"
    cp -r $(python -c 'from swm.golden import PROJECT_FILES; print(*PROJECT_FILES)') "$1"/
    find "$1" -name __pycache__ -prune -exec rm -rf {} +
}

run() {  # run DIR LOG SNAKEMAKE-ARGS...: Snakemake in DIR under the hard limit, output to LOG
    local dir=$1 log=$2
    shift 2
    local rc=0
    (cd "$dir" && timeout -s KILL $HARD_LIMIT python -m snakemake "$@") >"$log" 2>&1 || rc=$?
    if [ $rc -eq 137 ]; then
        (cd "$dir" && python -m snakemake --unlock "${SMOKE_CONFIG[@]}" >/dev/null 2>&1) || true
        fail "snakemake killed after ${HARD_LIMIT}s in $dir (log: $log)"
    fi
    return $rc
}

artifacts() {  # every artifact of a run but the timed ones (swm/audit/timed.py: latency, plan time)
    (cd "$1" && find data results tables figures -type f | python -m swm.audit.timed)
}

same_bytes() {  # same_bytes LOCAL SLURM: the same artifacts with the same bytes
    local here there n=0 path
    here=$(artifacts "$1") || fail "cannot list the artifacts of $1"
    there=$(artifacts "$2") || fail "cannot list the artifacts of $2"
    [ -n "$here" ] || fail "$1 has no artifacts to compare"
    [ "$here" = "$there" ] || fail "$2 has other artifacts than $1"
    while read -r path; do
        cmp -s "$1/$path" "$2/$path" || fail "$path differs between the local and the Slurm run"
        n=$((n + 1))
    done <<<"$here"
    say "$n artifacts byte-identical to the local run's"
}

audit_all() {  # audit_all DIR: every artifact and number of DIR's tree checked (swm audit)
    (cd "$1" && python -m swm audit --all --recompute 2>&1)
}

slurm_ids() { grep -o 'submitted with SLURM jobid [0-9]*' "$1" | awk '{print $NF}' | paste -sd, -; }

# --- bring-up ------------------------------------------------------------------------
t=$(now)
# the executor plugin is in requirements.lock, which install.sh installed
python -m swm.environment --check >"$scratch/lock.log" 2>&1 || fail "$(cat "$scratch/lock.log")"
python -c 'import snakemake_executor_plugin_slurm' 2>/dev/null || fail "snakemake-executor-plugin-slurm is not installed: run ./install.sh"
# Another run's cluster (its configs linked from /etc/slurm, its daemons alive): stop before
# the teardown is armed, whose scancel -u and `down` (munged's pid file is the Debian
# package's, shared) would end that run's jobs and daemons. A run stopped before its
# teardown leaves only links behind, which `up` replaces.
if owner=$(.ci/slurm-cluster.sh busy); then
    rm -rf "$scratch"
    fail "a Slurm cluster of another Slurm stage is up in $owner; not touching it"
fi
trap teardown EXIT
timeout -s KILL 300 .ci/slurm-cluster.sh up "$scratch/cluster"
say "bring-up (packages, configs, daemons): $(since "$t") s"

# --- the smoke DAG, locally and under Slurm -----------------------------------------------
copy_project "$scratch/local"
t=$(now)
run "$scratch/local" "$scratch/local.log" --cores 2 --profile workflow/profiles/smoke || fail "local smoke run (log: $scratch/local.log)"
say "smoke DAG locally (-c2): $(since "$t") s"

copy_project "$scratch/slurm"
t=$(now)
run "$scratch/slurm" "$scratch/slurm.log" --profile workflow/profiles/slurm "${SMOKE_CONFIG[@]}" ||
    fail "smoke run under Slurm (log: $scratch/slurm.log)"
say "smoke DAG under Slurm: $(since "$t") s"
jobs=$(sed -n '/^Job stats:/,/^$/p' "$scratch/slurm.log" | awk '$1 == "total" {print $2}')
ids=$(slurm_ids "$scratch/slurm.log")
say "Slurm submissions: $(tr , '\n' <<<"$ids" | wc -l) for $((jobs - 1)) rule jobs (and the local target rule)"
same_bytes "$scratch/local" "$scratch/slurm"
t=$(now)
said=$(audit_all "$scratch/slurm") || fail "audit of the Slurm-built tree: $said"
say "audit --all --recompute of the Slurm-built tree: $said ($(since "$t") s)"

SACCT=(sacct -X -n -P -j "$ids" -o JobID,Comment,ReqCPUS,ReqMem,Timelimit,State,ExitCode)
for _ in $(seq 30); do  # slurmctld hands finished jobs to slurmdbd within seconds
    [ "$("${SACCT[@]}" | grep -c '|COMPLETED|0:0$')" -eq "$(tr , '\n' <<<"$ids" | wc -l)" ] && break
    sleep 1
done
say "sacct (JobID|Comment|ReqCPUS|ReqMem|Timelimit|State|ExitCode):"
"${SACCT[@]}" | sed 's/^/    /'
[ "$("${SACCT[@]}" | grep -c '|COMPLETED|0:0$')" -eq "$(tr , '\n' <<<"$ids" | wc -l)" ] ||
    fail "sacct does not list every submission as COMPLETED with exit code 0"
# the smoke config's jobs have one thread each, and a submission runs its jobs one at a time:
# only the render submission may ask for two cores (workflow/profiles/slurm/config.yaml)
"${SACCT[@]}" | awk -F'|' '$3 != 1 && $2 !~ /^rule_render_/ { wide = 1 } END { exit wide }' ||
    fail "a submission other than the render group's asks for more than one CPU"
for rule in generate split train evaluate render; do
    "${SACCT[@]}" | grep -q "|rule_${rule}_" || fail "sacct lists no job of rule or group $rule"
done

# --- a job made to fail, then fixed ------------------------------------------------------
checkpoint=results/models/noop/N3/seed0/model.pt
echo "not a checkpoint" >"$scratch/slurm/$checkpoint"
said=$(audit_all "$scratch/slurm") && fail "audit --all finds the tree clean with a corrupted $checkpoint"
grep -q "STALE $checkpoint: not a readable checkpoint" <<<"$said" || fail "audit does not name $checkpoint: $said"
say "audit names the corrupted checkpoint, among $(grep -c '^  STALE' <<<"$said") stale links: $checkpoint: not a readable checkpoint"
t=$(now)
if run "$scratch/slurm" "$scratch/fail.log" --profile workflow/profiles/slurm "${SMOKE_CONFIG[@]}"; then
    fail "Snakemake exited 0 on a corrupted $checkpoint (log: $scratch/fail.log)"
fi
# both jobs that read it share a group, so which fails first varies: that one's log says why
readers=(logs/evaluate/noop_N3.log logs/evaluate/diagnosis/noop_N3.log)
(cd "$scratch/slurm" && grep -q "not a readable checkpoint" "${readers[@]}") ||
    fail "no failed job's log says why (${readers[*]})"
ids=$(slurm_ids "$scratch/fail.log")
for _ in $(seq 30); do
    sacct -X -n -P -j "$ids" -o State,ExitCode | grep -q '^FAILED|1:0$' && break
    sleep 1
done
sacct -X -n -P -j "$ids" -o JobID,Comment,State,ExitCode | sed 's/^/    /'
sacct -X -n -P -j "$ids" -o State,ExitCode | grep -q '^FAILED|1:0$' || fail "sacct shows no FAILED job"
say "corrupted checkpoint: job FAILED, Snakemake exited non-zero ($(since "$t") s)"
cp "$scratch/local/$checkpoint" "$scratch/slurm/$checkpoint"
t=$(now)
run "$scratch/slurm" "$scratch/rerun.log" --profile workflow/profiles/slurm "${SMOKE_CONFIG[@]}" ||
    fail "rerun after the fix (log: $scratch/rerun.log)"
same_bytes "$scratch/local" "$scratch/slurm"
say "rerun after the fix completed: $(since "$t") s"
said=$(audit_all "$scratch/slurm") || fail "audit after the fix: $said"
say "audit after the fix: $said"
