# The software of every rule, for `snakemake --sdm conda`; install.sh builds the same in .venv.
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
