#!/usr/bin/env bash
# A real single-node Slurm cluster with accounting (slurmdbd + MariaDB), from Debian packages,
# with every config, state, pid and log file under one scratch directory.
#
#   .ci/slurm-cluster.sh up DIR     install what is missing, write configs, start the daemons
#   .ci/slurm-cluster.sh down DIR   stop every daemon by its pid file, list any left running
#   .ci/slurm-cluster.sh busy       exit 0 and print its DIR if a cluster of this script is up
#                                   (its configs linked from /etc/slurm, a daemon of it alive)
#
# The configs are linked from /etc/slurm, where every Slurm command looks (SLURM_CONF would
# not do: the executor drops SLURM_* variables before it calls srun inside a job). Needs root
# (apt-get; the daemons run as root, munge and mysql). The reason for each setting is in the
# comment beside it.
set -euo pipefail

PACKAGES=(slurmctld slurmd slurm-client munge slurmdbd mariadb-server)
DB_PORT=3316  # not MariaDB's default port, so a system database on this machine is left alone
DB_PASS=swm-ci

usage() { echo "usage: $0 up|down DIR | busy" >&2; exit 2; }
CONFIGS=(slurm.conf slurmdbd.conf)  # in a cluster's DIR, linked from /etc/slurm
DAEMONS=(munged mariadbd slurmdbd slurmctld slurmd)  # in the order they start

pidfile() {  # pidfile DIR DAEMON: where DAEMON of the cluster in DIR writes its pid
    case $2 in
        munged) echo /run/munge/munged.pid ;;  # the Debian package's path
        mariadbd) echo "$1/run/mariadb.pid" ;;
        *) echo "$1/run/$2.pid" ;;
    esac
}

wait_for() {  # wait_for SECONDS DESCRIPTION COMMAND...: retry COMMAND every 0.5 s
    local seconds=$1 what=$2
    shift 2
    for _ in $(seq $((seconds * 2))); do
        "$@" >/dev/null 2>&1 && return 0
        sleep 0.5
    done
    echo "slurm-cluster: $what not ready after ${seconds}s; logs in $dir/log" >&2
    return 1
}

install_packages() {
    local missing=()
    for p in "${PACKAGES[@]}"; do
        dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

write_configs() {
    local host node mem
    host=$(hostname -s)
    node=$(slurmd -C | head -1)                   # NodeName=... CPUs=... RealMemory=...
    mem=$(sed -E 's/.*RealMemory=([0-9]+).*/\1/' <<<"$node")
    node=$(sed -E "s/RealMemory=[0-9]+/RealMemory=$((mem * 9 / 10))/" <<<"$node")  # else: drained
    mkdir -p "$dir"/{run,log,state,spool,mysql}
    cat >"$dir/slurm.conf" <<EOF
ClusterName=swm
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
# finished jobs stay visible to squeue for a while (the executor's fallback status source)
MinJobAge=300
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStorageEnforce=associations
# the executor names the rule in the job comment: keep it for sacct
AccountingStoreFlags=job_comment
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherFrequency=5
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
    cat >"$dir/slurmdbd.conf" <<EOF
DbdHost=localhost
SlurmUser=root
AuthType=auth/munge
PidFile=$dir/run/slurmdbd.pid
LogFile=$dir/log/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=$DB_PORT
StorageUser=slurm
StoragePass=$DB_PASS
StorageLoc=slurm_acct_db
EOF
    chmod 600 "$dir/slurmdbd.conf"
    for f in "${CONFIGS[@]}"; do
        local link=/etc/slurm/$f
        if [ -L "$link" ] && [ "$(readlink "$link")" != "$dir/$f" ]; then
            # left by a run that was stopped before its teardown (a killed session, a reboot)
            if owner=$(busy); then
                echo "slurm-cluster: $link is the cluster's in $owner, which is up; not replacing it" >&2
                return 1
            fi
            echo "slurm-cluster: replacing $link -> $(readlink "$link") (no daemon of that cluster runs)"
        elif [ -e "$link" ] && [ ! -L "$link" ]; then
            echo "slurm-cluster: $link exists and is not a cluster of this script's; not replacing it" >&2
            return 1
        fi
        ln -sfn "$dir/$f" "$link"
    done
}

start_munge() {
    install -d -o munge -g munge -m 0755 /run/munge
    local pid
    pid=$(pid_in "$(pidfile "$dir" munged)")
    if alive "$pid" munged; then  # an interrupted run's, no cluster of it up
        echo "slurm-cluster: munged already runs (pid $pid); using it"
    else
        runuser -u munge -- /usr/sbin/munged
    fi
    wait_for 10 munged munge -n
}

start_mariadb() {
    chown mysql:mysql "$dir/mysql" "$dir/run" "$dir/log"
    [ -d "$dir/mysql/mysql" ] || mariadb-install-db --no-defaults --user=mysql --datadir="$dir/mysql" \
        --auth-root-authentication-method=socket >"$dir/log/mariadb-install.log" 2>&1
    # its own session, so no signal to the caller's process group reaches it
    setsid mariadbd --no-defaults --user=mysql --datadir="$dir/mysql" --socket="$dir/run/mysqld.sock" \
        --pid-file="$dir/run/mariadb.pid" --log-error="$dir/log/mariadb.log" \
        --bind-address=127.0.0.1 --port=$DB_PORT </dev/null >/dev/null 2>&1 &
    wait_for 30 mariadb mariadb --socket="$dir/run/mysqld.sock" -u root -e "select 1"
    mariadb --socket="$dir/run/mysqld.sock" -u root <<EOF
CREATE DATABASE IF NOT EXISTS slurm_acct_db;
CREATE USER IF NOT EXISTS 'slurm'@'127.0.0.1' IDENTIFIED BY '$DB_PASS';
CREATE USER IF NOT EXISTS 'slurm'@'localhost' IDENTIFIED BY '$DB_PASS';
GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';
GRANT ALL ON slurm_acct_db.* TO 'slurm'@'localhost';
EOF
}

start_slurm() {
    slurmdbd
    wait_for 30 slurmdbd sacctmgr -n list cluster
    sacctmgr -i add cluster swm >/dev/null
    sacctmgr -i add account swm Description=swm Organization=swm >/dev/null
    sacctmgr -i add user "$(id -un)" DefaultAccount=swm >/dev/null
    slurmctld
    slurmd
    wait_for 30 "the node" bash -c "sinfo -h -N -o %T | grep -qx idle"
    timeout -s KILL 30 srun -N1 hostname >/dev/null
}

up() {
    if [ -n "$(ls -A "$dir")" ]; then
        echo "slurm-cluster: $dir is not empty; give a new directory" >&2
        return 1
    fi
    install_packages
    write_configs
    start_munge
    start_mariadb
    start_slurm
    echo "slurm-cluster: up in $dir"
}

pid_in() { cat "$1" 2>/dev/null || true; }  # a pid file's pid, or nothing (a daemon removes it as it exits)

alive() {  # alive PID DAEMON: PID runs DAEMON and is no zombie (a killed daemon can linger as
    # <defunct>; after a reboot a pid from a pid file may be another program's)
    [ -n "$1" ] && [ "$(cat "/proc/$1/comm" 2>/dev/null)" = "$2" ] &&
        [ "$(awk '{print $3}' "/proc/$1/stat" 2>/dev/null)" != Z ]
}

busy() {  # the DIR of the cluster /etc/slurm links to, if a daemon of its own runs
    local conf owner d
    conf=$(readlink /etc/slurm/slurm.conf) || return 1
    owner=$(dirname "$conf")
    for d in "${DAEMONS[@]:1}"; do  # munged is shared with any other user of munge
        alive "$(pid_in "$(pidfile "$owner" "$d")")" "$d" && echo "$owner" && return 0
    done
    return 1
}

down() {
    local pid daemon state comm i left=()
    for ((i = ${#DAEMONS[@]} - 1; i >= 0; i--)); do  # the reverse of the start order
        daemon=${DAEMONS[i]}
        pid=$(pid_in "$(pidfile "$dir" "$daemon")")
        alive "$pid" "$daemon" || continue
        kill -TERM "$pid" 2>/dev/null || true
        for _ in $(seq 60); do alive "$pid" "$daemon" || break; sleep 0.5; done  # MariaDB takes seconds
        alive "$pid" "$daemon" && kill -KILL "$pid" 2>/dev/null || true
        for _ in $(seq 10); do alive "$pid" "$daemon" || break; sleep 0.5; done
    done
    for f in "${CONFIGS[@]}"; do
        [ "$(readlink "/etc/slurm/$f")" = "$dir/$f" ] && rm "/etc/slurm/$f"
    done
    sleep 0.5
    # what is left of these programs, the daemons and any job step's slurmstepd
    while read -r pid state comm; do
        [[ $state == Z* ]] || left+=("$pid ($comm)")  # a zombie is gone but not reaped
    done < <(ps -eo pid=,stat=,comm= | awk '$3 ~ /^(munged|mariadbd|slurmdbd|slurmctld|slurmd|slurmstepd)$/')
    if [ ${#left[@]} -eq 0 ]; then
        echo "slurm-cluster: down; daemons still running: none"
    else
        echo "slurm-cluster: down; daemons still running: ${left[*]}" >&2
        return 1
    fi
}

case "$*" in
    "busy") busy ;;
    "up "* | "down "*)
        [ $# -eq 2 ] || usage
        dir=$(mkdir -p "$2" && cd "$2" && pwd)
        "$1"
        ;;
    *) usage ;;
esac
