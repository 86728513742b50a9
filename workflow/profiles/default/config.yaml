# Used automatically when no --profile is given.
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
