# Local execution on a 2-core machine (Snakemake picks this workflow profile up by default).
cores: 2
# Print the reason a job is (re)scheduled and the shell command of failing jobs.
printshellcmds: true
show-failed-logs: true
# Wait for files on slow file systems before declaring them missing.
latency-wait: 10
# Delete outputs of failed jobs; never keep incomplete files.
keep-incomplete: false
# Rerun jobs whose params, code, input or software environment changed.
rerun-triggers: [mtime, params, input, code]
# After an interrupted run (killed, power loss), redo jobs whose outputs may be incomplete.
rerun-incomplete: true
