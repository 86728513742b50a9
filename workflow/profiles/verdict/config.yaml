# The verdict-grade study: `snakemake -c2 --profile workflow/profiles/verdict TARGET` (profiles/default/
# adds its settings to every run, this one's too). The seeds the ten-seed build's undecided claims
# ask for (their "to decide", results/claims.json), in blocks after the paper's (swm/jobs.py): its tree
# holds seeds 0-9 byte for byte as the ten-seed build makes them, so a built ten-seed tree runs only
# the added seeds' jobs and the renders. Its cost: benchmarks/README.md.
configfile: [config.yaml, workflow/profiles/verdict/study.yaml]
