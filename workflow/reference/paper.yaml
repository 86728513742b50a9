# Numbers "Modeling What Changes" reports (its Tables I-IX and numbers its text quotes), used
# to build tables/comparison.tex beside ours and to test the claims ledger's readings on the
# paper's own numbers: results always come from runs, never from here.
# Each group is one paper table: the seeds it used ("all": mean over the config's seeds,
# or a list), an optional note for the caption, the metric kind (default onestep; rollout
# with its horizon; planning, whose "model" is the planning condition), and rows of (label,
# model, metric field, value per N) or of (label, macro of tables/numbers.tex, value per N or
# one value) for numbers derived from several cells. A row may name its own seeds (a per-seed
# value, or a condition that runs once), digits (2 for success rates) and, for a planning
# success rate, its episodes (default 20). The claims ledger's checks also run on these
# numbers (swm/reproduction/papers.py): the paper's own tables are the ledger's test.

- table: "Table I (headline)"
  seeds: all
  rows:
    - {label: "sparse F1", model: sparse, field: detection.f1, values: {3: 0.867, 5: 0.802, 8: 0.829}}
    - {label: "sparse $L_2$", model: sparse, field: l2.overall, values: {3: 0.136, 5: 0.101, 8: 0.071}}
    - {label: "dense $L_2$", model: dense, field: l2.overall, values: {3: 0.347, 5: 0.319, 8: 0.329}}

- table: "Table II (ladder)"
  seeds: [0]
  rows:
    - {label: "dense $L_2$", model: dense, field: l2.overall, values: {3: 0.367, 5: 0.318, 8: 0.354}}
    - {label: "oc-abs $L_2$", model: oc_abs, field: l2.overall, values: {3: 0.239, 5: 0.194, 8: 0.187}}
    - {label: "oc-res $L_2$", model: oc_res, field: l2.overall, values: {3: 0.221, 5: 0.171, 8: 0.159}}
    - {label: "sparse $L_2$", model: sparse, field: l2.overall, values: {3: 0.116, 5: 0.104, 8: 0.081}}
    - {label: "no-op $L_2$", model: noop, field: l2.overall, values: {3: 0.128, 5: 0.107, 8: 0.081}}
    - {label: "ungated F1", model: dense, field: detection.f1, values: {3: 0.538, 5: 0.388, 8: 0.294}}
    - {label: "ungated F1 (oc-res, the same column)", model: oc_res, field: detection.f1, values: {3: 0.538, 5: 0.388, 8: 0.294}}
    - {label: "sparse F1", model: sparse, field: detection.f1, values: {3: 0.885, 5: 0.777, 8: 0.837}}

- table: "Table VII (parameter-matched dense)"
  seeds: [0]
  rows:
    - {label: "dense-matched $L_2$", model: dense_matched, field: l2.overall, values: {3: 0.363, 5: 0.363, 8: 0.415}}
    - {label: "dense-matched F1", model: dense_matched, field: detection.f1, values: {3: 0.538, 5: 0.388, 8: 0.294}}

- table: "Table VIII (oracle gate)"
  seeds: [0]
  rows:
    - {label: "predicted gate $L_2^{ch}$", model: sparse, field: l2.changed, values: {3: 0.312, 5: 0.426, 8: 0.466}}
    - {label: "oracle gate $L_2^{ch}$", model: sparse, field: oracle_gate.l2_changed, values: {3: 0.314, 5: 0.432, 8: 0.474}}
    - {label: "no-op $L_2^{ch}$", model: noop, field: l2.changed, values: {3: 0.348, 5: 0.446, 8: 0.470}}

- table: "Table VI (sparsity ablation, N=3)"
  seeds: [0]
  note: "the paper's sweep was scored on the validation split"
  rows:
    - {label: "$\\lambda_s{=}0$ F1", model: sparse_ls0, field: detection.f1, values: {3: 0.873}}
    - {label: "$\\lambda_s{=}0$ precision", model: sparse_ls0, field: detection.precision, values: {3: 0.941}}
    - {label: "$\\lambda_s{=}0$ recall", model: sparse_ls0, field: detection.recall, values: {3: 0.814}}
    - {label: "$\\lambda_s{=}0$ overall $L_2$", model: sparse_ls0, field: l2.overall, values: {3: 0.146}}
    - {label: "$\\lambda_s{=}1$ F1", model: sparse_ls1, field: detection.f1, values: {3: 0.815}}
    - {label: "$\\lambda_s{=}1$ precision", model: sparse_ls1, field: detection.precision, values: {3: 0.965}}
    - {label: "$\\lambda_s{=}1$ recall", model: sparse_ls1, field: detection.recall, values: {3: 0.705}}
    - {label: "$\\lambda_s{=}1$ overall $L_2$", model: sparse_ls1, field: l2.overall, values: {3: 0.143}}

- table: "Table V (efficiency)"
  seeds: all
  kind: efficiency
  rows:
    - {label: "sparse params", model: sparse, field: params, digits: 0, values: {3: 6916, 5: 8452, 8: 10756}}
    - {label: "dense params", model: dense, field: params, digits: 0, values: {3: 76809, 5: 82959, 8: 92184}}
    - {label: "sparse FLOPs", model: sparse, field: flops, digits: 0, values: {3: 39936, 5: 81920, 8: 167936}}
    - {label: "dense FLOPs", model: dense, field: flops, digits: 0, values: {3: 152576, 5: 164864, 8: 183296}}

- table: "Sec. VI text (unchanged objects, N=3)"
  seeds: [0]
  rows:
    - {label: "dense $L_2^{unch}$", model: dense, field: l2.unchanged, values: {3: 0.211}}
    - {label: "oc-abs $L_2^{unch}$", model: oc_abs, field: l2.unchanged, values: {3: 0.111}}
    - {label: "oc-res $L_2^{unch}$", model: oc_res, field: l2.unchanged, values: {3: 0.086}}
    - {label: "sparse $L_2^{unch}$", model: sparse, field: l2.unchanged, values: {3: 0.001}}

- table: "Table III (rollout)"
  seeds: all
  kind: rollout
  horizon: 20
  note: "movers: objects whose pose at the horizon differs from the start by more than the change thresholds (ours); the paper calls its column $L_2^{ch}$"
  rows:
    - {label: "sparse $L_2$", model: sparse, field: l2.overall, values: {3: 0.373, 5: 0.293, 8: 0.182}}
    - {label: "dense $L_2$", model: dense, field: l2.overall, values: {3: 1.241, 5: 1.097, 8: 1.170}}
    - {label: "no-op $L_2$", model: noop, field: l2.overall, values: {3: 0.277, 5: 0.180, 8: 0.108}}
    - {label: "sparse movers $L_2$", model: sparse, field: l2.mover, values: {3: 0.61, 5: 0.71, 8: 0.74}}
    - {label: "no-op movers $L_2$", model: noop, field: l2.mover, values: {3: 0.58, 5: 0.68, 8: 0.73}}
    - {label: "sparse vs dense (dense / sparse)", macro: SparseDenseRolloutRatio, values: {3: 3.4, 5: 3.8, 8: 6.4}}

- table: "Sec. VII text (transfer)"
  seeds: [0]
  note: "count-invariant sparse, trained at each N and run on every N"
  rows:
    - {label: "transfer F1, diagonal", macro: TransferFoneDiagonal, value: 0.832}
    - {label: "transfer F1, off-diagonal", macro: TransferFoneOffDiagonal, value: 0.827}
    - {label: "transfer retention (\\%)", macro: TransferRetention, value: 99.4}

- table: "Sec. VII text (sample efficiency)"
  seeds: [0]
  note: "F1 trained on 25\\% of the train episodes as a share of F1 on all of them (the paper says about 90\\%)"
  rows:
    - {label: "sparse F1 share at 25\\% (\\%)", macro: SparseFoneSharePctTwoFive, values: {3: 90}}

- table: "Table IV and App. G (planning)"
  seeds: all
  kind: planning
  note: "the paper's $\\pm$ (Table IV, App.~G) is the population std (ddof 0: 0.25/0.15/0.30 gives 0.06), ours the sample std (0.08 for the same values); the paper's oracle ran 10 episodes, ours the same 20 as every condition; the paper ran oracle, scripted and random once (at seed 0); we now play random once per training seed (the oracle and scripted still once), and random's rows here read our seed 0, the seed of the paper's run; the text's \\emph{halves final distance} (round 1 to round 2) has no printed number behind it, taken as 2.0"
  rows:
    - {label: "oracle success", model: oracle, field: success, seeds: [0], digits: 2, episodes: 10, values: {3: 1.00}}
    - {label: "oracle final distance", model: oracle, field: final_distance, seeds: [0], values: {3: 0.001}}
    - {label: "oracle steps (solved episodes, text: about 11)", model: oracle, field: steps_success, seeds: [0], digits: 1, values: {3: 11}}
    - {label: "scripted success", model: scripted, field: success, seeds: [0], digits: 2, values: {3: 0.95}}
    - {label: "scripted final distance", model: scripted, field: final_distance, seeds: [0], values: {3: 0.045}}
    - {label: "random success", model: random, field: success, seeds: [0], digits: 2, values: {3: 0.15}}
    - {label: "random final distance", model: random, field: final_distance, seeds: [0], values: {3: 0.281}}
    - {label: "sparse (contact) success", model: sparse_contact, field: success, digits: 2, values: {3: 0.23}}
    - {label: "sparse (contact) final distance", model: sparse_contact, field: final_distance, values: {3: 0.204}}
    - {label: "dense (diverse data) success", model: dense_planning, field: success, digits: 2, values: {3: 0.00}}
    - {label: "dense (diverse data) final distance", model: dense_planning, field: final_distance, values: {3: 0.318}}
    - {label: "round 1: sparse success", model: sparse_round1, field: success, digits: 2, values: {3: 0.00}}
    - {label: "round 1: dense success", model: dense_round1, field: success, digits: 2, values: {3: 0.00}}
    - {label: "sparse (contact) success, seed 0", model: sparse_contact, field: success, seeds: [0], digits: 2, values: {3: 0.25}}
    - {label: "sparse (contact) success, seed 1", model: sparse_contact, field: success, seeds: [1], digits: 2, values: {3: 0.15}}
    - {label: "sparse (contact) success, seed 2", model: sparse_contact, field: success, seeds: [2], digits: 2, values: {3: 0.30}}
    - {label: "sparse (contact) final distance, seed 0", model: sparse_contact, field: final_distance, seeds: [0], values: {3: 0.188}}
    - {label: "sparse (contact) final distance, seed 1", model: sparse_contact, field: final_distance, seeds: [1], values: {3: 0.231}}
    - {label: "sparse (contact) final distance, seed 2", model: sparse_contact, field: final_distance, seeds: [2], values: {3: 0.193}}
    - {label: "dense (diverse data) success, seed 0", model: dense_planning, field: success, seeds: [0], digits: 2, values: {3: 0.00}}
    - {label: "dense (diverse data) success, seed 1", model: dense_planning, field: success, seeds: [1], digits: 2, values: {3: 0.00}}
    - {label: "dense (diverse data) success, seed 2", model: dense_planning, field: success, seeds: [2], digits: 2, values: {3: 0.00}}
    - {label: "sparse weakest seed's success (text: exactly 0.15)", macro: SparseContactSuccessSeedMin, values: {3: 0.15}}
    - {label: "sparse success, round 2 $-$ round 1 (0.00 to 0.23)", macro: SparseContactSparseRoundOneSuccessGain, values: {3: 0.23}}
    - {label: "sparse final distance, round 1 / round 2 (text: halves)", macro: SparseContactSparseRoundOneFinalDistRatio, values: {3: 2.0}}
