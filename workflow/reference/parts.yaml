# The reproduction report's parts, in the paper's order: each is one section of
# reports/reproduction.pdf and one category of the Snakemake report. A part names the paper's
# sections it reproduces (`paper`), the claims of workflow/reference/claims.yaml it judges
# (each claim in exactly one part; a claim repeated across the paper sits where its numbers are
# read), and what it shows in order: our tables and figures (by their names in swm/render's
# TABLES and FIGURES) with the title the contents give them and, for one the paper numbers,
# that number (`number`: its caption reads "Table I (ours)"), and the paper's numbers beside
# ours (`compared`: a table of workflow/reference/paper.yaml). A table or figure no part shows
# is set in a closing section of its own; tests/test_reproduction.py checks that none is left.

- part: prediction
  title: One-step prediction
  paper: Sec. V and App. C
  claims: [C01, C02, C03, C04, C05, C06, C07, C16, C17, C18, C19, C20, C21, C78, C80, C61, C62, C63, C71, C72]
  show:
    - {table: headline, number: "Table I", title: "prediction accuracy and efficiency"}
    - {compared: "Table I (headline)"}
    - {figure: qualitative, number: "Fig. 2", title: "predicted per-object displacement"}
    - {table: efficiency, number: "Table V", title: "parameters, operations and CPU latency"}
    - {compared: "Table V (efficiency)"}

- part: ladder
  title: Why it wins, the capacity ladder
  paper: Sec. VI and App. D-F
  claims: [C22, C23, C24, C25, C26, C27, C74, C29, C30, C31, C32, C33, C34, C35, C77, C36, C64, C65, C66, C76,
           C67, C75, C68]
  show:
    - {table: ladder, number: "Table II", title: "the capacity-matched ladder"}
    - {compared: "Table II (ladder)"}
    - {compared: "Sec. VI text (unchanged objects, N=3)"}
    - {figure: deadband, title: "The ungated models' deadband sweep (ours)"}
    - {table: ablation, number: "Table VI", title: "the sparsity weight"}
    - {compared: "Table VI (sparsity ablation, N=3)"}
    - {table: matched, number: "Table VII", title: "sparse against the parameter-matched dense"}
    - {compared: "Table VII (parameter-matched dense)"}
    - {table: oraclegate, number: "Table VIII", title: "the oracle gate"}
    - {compared: "Table VIII (oracle gate)"}

- part: rollouts
  title: Rollouts
  paper: Sec. VII and Fig. 3 (a)
  claims: [C09, C10, C73, C37, C38, C39, C40, C41]
  show:
    - {table: rollout, number: "Table III", title: "autoregressive rollout"}
    - {compared: "Table III (rollout)"}
    - {figure: worldmodel, number: "Fig. 3", title: "rollout, transfer and sample efficiency"}

- part: transfer
  title: Cross-count transfer
  paper: Sec. VII and Fig. 3 (b)
  claims: [C08, C42, C43]
  show:
    - {table: transfer, title: "Fig. 3 (b) as a table: transfer F1 (ours)"}
    - {compared: "Sec. VII text (transfer)"}

- part: efficiency
  title: Sample efficiency
  paper: Sec. VII and Fig. 3 (c)
  claims: [C44, C45, C46]
  show:
    - {compared: "Sec. VII text (sample efficiency)"}

- part: planning
  title: Planning
  paper: Sec. VIII, Sec. IX and App. G
  claims: [C11, C12, C13, C14, C15, C47, C48, C49, C50, C51, C52, C53, C54, C55, C56, C57, C58, C59, C60, C79,
           C69, C70]
  show:
    - {table: planning, number: "Table IV", title: "planning success"}
    - {table: planseed, number: "Table IX", title: "planning per training seed"}
    - {compared: "Table IV and App. G (planning)"}

- part: diagnosis
  title: "The rollout diagnosis (ours)"
  paper: none (why sparse's rollout stays above no-op's)
  claims: []
  show:
    - {table: rollout_diagnosis, title: "The rollout diagnosis (ours)"}
    - {figure: rollout_diagnosis, title: "The rollout diagnosis by horizon (ours)"}
