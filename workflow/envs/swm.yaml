# The software of every rule, for `snakemake --sdm conda`; install.sh builds the same in .venv.
# The last line installs this project itself (editable, from the tree this file is in), so a
# job finds `python -m swm` wherever it runs, not only from the repository root.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - torch==2.13.0
      - mujoco>=4.0.1
      - numpy>=2.0
      - pandas>=2.2
      - pyarrow>=16
      - matplotlib>=3.9
      - pyyaml>=6
      - tqdm>=4.66
      - --editable ../..
