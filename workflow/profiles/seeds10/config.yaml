# The paper's study at ten seeds: `snakemake -c2 --profile workflow/profiles/seeds10 TARGET`
# (profiles/default/ adds its settings to every run, this one's too). Its tree holds seeds
# 0-2 byte for byte as the paper build makes them (training and evaluation jobs cover one
# block of seeds, swm/jobs.py), so the verdicts at the paper's three seeds and at all ten
# come from one tree.
configfile: [config.yaml, workflow/profiles/seeds10/study.yaml]
