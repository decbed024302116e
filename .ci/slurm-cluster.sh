#!/usr/bin/env bash
# A real single-node SLURM cluster on this machine, for the SLURM tests and benchmark.
#
#   .ci/slurm-cluster.sh start    install Debian's slurmctld slurmd slurm-client munge if missing
#                                 (needs root), write slurm.conf, start munged, slurmctld, slurmd,
#                                 wait until sinfo reports the node idle
#   .ci/slurm-cluster.sh status   print whether the daemons run and what sinfo says (exit 1 if down)
#   .ci/slurm-cluster.sh stop     stop the daemons this script started (by their pid files)
#
# Everything the cluster writes (state, spool, logs, pid files) lives under VPRUN_SLURM_DIR
# (default /tmp/vprun-slurm). The config goes to Debian's compiled-in path /etc/slurm/slurm.conf,
# so that sbatch, squeue and sinfo find it without SLURM_CONF; an /etc/slurm/slurm.conf that this
# script did not write is never overwritten. Tested with Debian 12's Slurm 22.05 and munge 0.5.15.
#
# Settings the Snakemake SLURM executor plugin (2.8.0) needs here:
# - no accounting storage, so `sacct` cannot see jobs: the profile uses `slurm-status-command: squeue`,
#   which the plugin accepts only with MinJobAge >= 120 s (finished jobs stay visible to squeue);
#   MinJobAge is 3600 s here.
# - one default partition named "main" (workflow/profiles/slurm/profile.yaml requests it).
set -euo pipefail

SCRATCH="${VPRUN_SLURM_DIR:-/tmp/vprun-slurm}"
CONF="/etc/slurm/slurm.conf"
MARKER="# written by vprun .ci/slurm-cluster.sh"
PARTITION="main"
MUNGE_SOCKET="/run/munge/munge.socket.2"
START_TIMEOUT_S="${VPRUN_SLURM_TIMEOUT_S:-90}"

log() { printf 'slurm-cluster: %s\n' "$*" >&2; }
die() { log "ERROR: $*"; exit 1; }

pidfile_of() { # munged writes as the munge user, into a folder of its own
    if [[ "$1" == munged ]]; then echo "$SCRATCH/munge/munged.pid"; else echo "$SCRATCH/run/$1.pid"; fi
}

pid_alive() { # pid_alive PIDFILE -> 0 if the daemon named in PIDFILE runs (not a reused pid)
    local pid name
    [[ -s "$1" ]] || return 1
    pid="$(cat "$1")"
    name="$(basename "$1" .pid)"
    kill -0 "$pid" 2>/dev/null || return 1
    # /proc/PID/comm is cut at 15 characters; slurmctld and slurmd may show as *-wlm.
    [[ "$(cat "/proc/$pid/comm" 2>/dev/null)" == "$name"* ]]
}

show_log_tails() {
    local f
    for f in "$SCRATCH/log/munged.log" "$SCRATCH/log/slurmctld.log" "$SCRATCH/log/slurmd.log"; do
        if [[ -f "$f" ]]; then
            log "---- last lines of $f"
            tail -n 25 "$f" >&2
        else
            log "---- $f does not exist"
        fi
    done
}

install_packages() {
    local missing=() pkg
    for pkg in slurmctld slurmd slurm-client munge; do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
    done
    [[ ${#missing[@]} -eq 0 ]] && return 0
    [[ $(id -u) -eq 0 ]] || die "packages missing (${missing[*]}) and not root: install them with apt-get as root"
    log "installing ${missing[*]} from Debian (apt-get update + install)"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    # --no-install-recommends: the daemons and clients only, no slurm-wlm docs or mail client.
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >"$SCRATCH/log/apt-get.log" 2>&1 \
        || { tail -n 30 "$SCRATCH/log/apt-get.log" >&2; die "apt-get install ${missing[*]} failed"; }
}

real_memory_mb() {
    # RealMemory must not exceed what slurmd measures (else the node is drained as "invalid");
    # use 80 % of what is available now, so that jobs' --mem requests fit into real free memory.
    awk '/^MemAvailable:/ {printf "%d\n", $2 / 1024 * 0.8}' /proc/meminfo
}

write_config() {
    if [[ -e "$CONF" ]] && ! grep -qF "$MARKER" "$CONF"; then
        die "$CONF exists and was not written by this script; not overwriting a site's configuration"
    fi
    local host cpus mem
    host="$(hostname -s)"
    cpus="$(nproc)"
    mem="$(real_memory_mb)"
    mkdir -p /etc/slurm
    cat >"$CONF.tmp" <<EOF
$MARKER (regenerated on every start; edit the script, not this file)
ClusterName=vprun
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CryptoType=crypto/munge
MpiDefault=none
SwitchType=switch/none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/affinity
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
SchedulerType=sched/backfill
ReturnToService=2
# No accounting: sacct is useless here, jobs are followed with squeue (see the header).
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
# Finished jobs stay in slurmctld (and squeue) this long (s); the executor plugin needs >= 120,
# the SLURM test looks up every job of a several-minute run in squeue after the run.
MinJobAge=3600
StateSaveLocation=$SCRATCH/state
SlurmdSpoolDir=$SCRATCH/spool
SlurmctldPidFile=$SCRATCH/run/slurmctld.pid
SlurmdPidFile=$SCRATCH/run/slurmd.pid
SlurmctldLogFile=$SCRATCH/log/slurmctld.log
SlurmdLogFile=$SCRATCH/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=$PARTITION Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
    mv "$CONF.tmp" "$CONF"
}

munge_works() { munge -n -S "$MUNGE_SOCKET" 2>/dev/null | unmunge -S "$MUNGE_SOCKET" >/dev/null 2>&1; }

start_munged() {
    if munge_works; then
        log "munged already answers on $MUNGE_SOCKET; using it"
        return 0
    fi
    if [[ ! -s /etc/munge/munge.key ]]; then
        log "creating /etc/munge/munge.key"
        mungekey --create --keyfile=/etc/munge/munge.key
    fi
    chown munge:munge /etc/munge/munge.key
    chmod 0400 /etc/munge/munge.key
    mkdir -p /run/munge "$SCRATCH/munge"
    chown munge:munge /run/munge "$SCRATCH/munge"
    chmod 0755 /run/munge
    touch "$SCRATCH/log/munged.log"
    chown munge:munge "$SCRATCH/log/munged.log"
    # munged refuses to run as root with a key owned by munge: run it as the munge user, as Debian does.
    runuser -u munge -- munged --socket="$MUNGE_SOCKET" \
        --pid-file="$SCRATCH/munge/munged.pid" --log-file="$SCRATCH/log/munged.log" \
        --seed-file="$SCRATCH/munge/munged.seed" || { show_log_tails; die "munged did not start"; }
    local i
    for i in $(seq 1 50); do
        munge_works && return 0
        sleep 0.1
    done
    show_log_tails
    die "munged does not answer on $MUNGE_SOCKET"
}

node_state() { sinfo --noheader --nodes="$(hostname -s)" --format=%T 2>/dev/null | head -n 1; }

cmd_start() {
    local t0 t1
    t0=$(date +%s.%N)
    mkdir -p "$SCRATCH"/{state,spool,run,log}
    install_packages
    t1=$(date +%s.%N)
    if pid_alive "$SCRATCH/run/slurmctld.pid" && pid_alive "$SCRATCH/run/slurmd.pid" \
        && [[ "$(node_state)" == idle* || "$(node_state)" == mix* || "$(node_state)" == alloc* ]]; then
        log "cluster already running (node $(hostname -s): $(node_state)); stop it first to apply a new slurm.conf"
        return 0
    fi
    [[ $(id -u) -eq 0 ]] || die "starting the daemons needs root"
    # Leftovers of a previous run (a crashed daemon) would keep a stale pid file or port.
    cmd_stop quiet
    write_config
    start_munged
    # -c: start clean, without jobs or node states saved by an earlier cluster in this folder.
    slurmctld -c || { show_log_tails; die "slurmctld did not start"; }
    slurmd || { show_log_tails; die "slurmd did not start"; }
    local deadline state
    deadline=$(($(date +%s) + START_TIMEOUT_S))
    while true; do
        state="$(node_state || true)"
        [[ "$state" == idle* ]] && break
        if [[ $(date +%s) -ge $deadline ]]; then
            log "node $(hostname -s) is '${state:-not reported}' after ${START_TIMEOUT_S} s, not idle"
            sinfo -N -l >&2 || true
            show_log_tails
            die "the SLURM cluster did not come up"
        fi
        if ! pid_alive "$SCRATCH/run/slurmctld.pid" || ! pid_alive "$SCRATCH/run/slurmd.pid"; then
            sleep 1 # a daemon may still be forking and writing its pid file
            if ! pid_alive "$SCRATCH/run/slurmctld.pid" || ! pid_alive "$SCRATCH/run/slurmd.pid"; then
                show_log_tails
                die "slurmctld or slurmd exited during start-up"
            fi
        fi
        sleep 0.2
    done
    local t2
    t2=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" -v c="$t2" -v host="$(hostname -s)" -v cpus="$(nproc)" \
        'BEGIN {printf "{\"install_s\": %.2f, \"daemons_to_idle_s\": %.2f, \"total_s\": %.2f, \"node\": \"%s\", \"cpus\": %d}\n", b - a, c - b, c - a, host, cpus}' \
        >"$SCRATCH/startup.json"
    log "cluster up: $(cat "$SCRATCH/startup.json")"
}

cancel_jobs() {
    # Jobs run under slurmstepd, which outlives slurmd: cancel them while slurmctld still runs.
    local jobs i
    jobs="$(squeue --noheader --states=PENDING,RUNNING,SUSPENDED,COMPLETING --format=%i 2>/dev/null || true)"
    [[ -n "$jobs" ]] || return 0
    log "cancelling jobs still queued or running: $(echo $jobs)"
    # shellcheck disable=SC2086 # one job id per word
    scancel $jobs || true
    for i in $(seq 1 100); do
        [[ -z "$(squeue --noheader --states=PENDING,RUNNING,SUSPENDED,COMPLETING --format=%i 2>/dev/null)" ]] && return 0
        sleep 0.1
    done
    log "jobs still listed after scancel; stopping the daemons anyway"
}

cmd_stop() {
    local quiet="${1:-}" name pidfile pid i
    if pid_alive "$SCRATCH/run/slurmctld.pid"; then
        cancel_jobs
    fi
    for name in slurmd slurmctld munged; do
        pidfile="$(pidfile_of "$name")"
        if pid_alive "$pidfile"; then
            pid="$(cat "$pidfile")"
            kill "$pid"
            for i in $(seq 1 50); do
                kill -0 "$pid" 2>/dev/null || break
                sleep 0.1
            done
            if kill -0 "$pid" 2>/dev/null; then
                log "$name ($pid) ignores SIGTERM; sending SIGKILL"
                kill -9 "$pid" 2>/dev/null || true
            fi
            [[ -n "$quiet" ]] || log "stopped $name ($pid)"
        fi
        rm -f "$pidfile"
    done
}

cmd_status() {
    local name up=0
    for name in munged slurmctld slurmd; do
        if pid_alive "$(pidfile_of "$name")"; then
            echo "$name: running (pid $(cat "$(pidfile_of "$name")"))"
        else
            echo "$name: not running"
            up=1
        fi
    done
    if command -v sinfo >/dev/null; then
        sinfo || up=1
    else
        echo "sinfo: not installed"
        up=1
    fi
    [[ -f "$SCRATCH/startup.json" ]] && echo "last start-up: $(cat "$SCRATCH/startup.json")"
    return $up
}

case "${1:-}" in
start) cmd_start ;;
stop) cmd_stop ;;
status) cmd_status ;;
*)
    echo "usage: $0 start|stop|status" >&2
    exit 2
    ;;
esac
