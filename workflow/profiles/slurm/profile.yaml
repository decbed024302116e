# Cluster execution through Snakemake's SLURM executor (snakemake-executor-plugin-slurm, pinned in
# environment-lock.txt). Run from the project root, on a node that can call sbatch:
#
#   snakemake --workflow-profile workflow/profiles/slurm
#
# For your site, change `slurm_partition` below (sinfo lists the partitions) and, where the site
# requires one, add `slurm_account: <your account>` to default-resources (sacctmgr show assoc
# user=$USER lists yours). Each rule's job is one sbatch submission; the small rules listed as
# `localrules` in the workflow run on the submitting node.
executor: slurm
# Jobs queued or running in SLURM at the same time.
jobs: 100
# Snakemake's own job scripts need no more than one core on the submit node.
local-cores: 1
default-resources:
  # The partition jobs go to: "main" is the single partition of the CI cluster (.ci/slurm-cluster.sh).
  slurm_partition: main
  # Wall-time limit per job (minutes).
  runtime: 30
  # Memory per job (MB, sbatch --mem).
  mem_mb: 2000
  cpus_per_task: 1
# Heavier jobs than the default. Keys that name no rule of the workflow are ignored.
set-resources:
  # One chunk of the general sweep (cluster-config.yaml: 200 gaits, about 15 s on one core here).
  sweep_chunk:
    runtime: 60
    mem_mb: 3000
# Settings merged over config/config.yaml for cluster runs (a larger sweep chunk per job).
# A profile's `config:` key cannot carry them: Snakemake passes its nested values on as strings,
# which the config schema rejects. If you pass your own --configfile, it replaces this entry:
# then give both, this one first (see README, "Running on a cluster").
configfile: cluster-config.yaml
# Job status through squeue: sacct needs SLURM's accounting database (slurmdbd), which many small
# clusters (and the CI cluster) do not run; without it the plugin never sees a job finish.
# The plugin accepts squeue only if slurm.conf keeps finished jobs (MinJobAge >= 120 s).
slurm-status-command: squeue
# First status check 2 s after submission (plugin default 40 s). The plugin then adds 10 s to the
# wait after each check that finds no job finished, and returns to this value when one finishes.
slurm-init-seconds-before-status-checks: 2
seconds-between-status-checks: 2
# Outputs written on a compute node may appear late on the submit node's shared file system.
latency-wait: 60
printshellcmds: true
show-failed-logs: true
keep-incomplete: false
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
