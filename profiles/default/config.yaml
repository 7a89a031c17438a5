# Used automatically by `snakemake` in this folder (workflow profile).
cores: 2
rerun-incomplete: true
printshellcmds: true
show-failed-logs: true
