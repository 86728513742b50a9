# The paper's claims, each with a check over our metrics (python -m swm claims; the check
# kinds and the quantities they compare are defined in swm/reproduction/checks.py and
# swm/results/quantities.py). Paper: "Modeling What Changes: Sparse, Residual World Models for
# Object-Centric Manipulation"; sections and tables by the paper's own numbering.
#
# Each entry: id; section; claim (our paraphrase); paper (its numbers, as text); optional tags
# (qualified: the paper itself hedges it; retracted: the paper takes it back; timed: a claim of
# wall time, not checked since the claims rebuild byte for byte; no table: the
# paper prints no number behind it); optional disagrees (the cell of the paper's own tables
# that contradicts its text, when the check fails on the paper's numbers); optional at (object
# counts: a list, planning, or all) and seeds (the paper's protocol for the claim: [0] where it
# used seed 0; default the config's seeds); check; optional cause (shown when the claim does
# not hold or holds in direction only; its numbers only as macros of tables/numbers.tex);
# optional requires (what the cause asserts beyond its numbers, checked wherever it is shown:
# another claim's verdict, {claim: C34, verdict: not reproduced}, or an order of two macros, {order:
# ['\A', '<', '\B']}; one that fails stops the claims job with one line naming the claim).
#
# The statistical policy, one for every check, is docs/claims.md (the check kinds are
# swm/reproduction/checks.py, the statistics swm/reproduction/equivalence.py, its margin rules
# equivalence.band). A number is written as the paper prints it (its digits are its
# precision); a number the paper states in words ("halves") is exact. No claim has a tolerance
# of its own. Every check also runs on the paper's own numbers (workflow/reference/paper.yaml),
# taken as exact; a claim must be reproduced there, unless the paper prints nothing behind it
# (no table) or the ledger names the table cell that contradicts it (disagrees).
# A claim repeated in the introduction or the conclusion is listed once, where the paper first
# makes it; a claim no metric of ours can check is a row with check {kind: none, why: ...}.
# Ids are never reused: C28 (the gate step larger than featurisation in absolute L2) is retired,
# a reading the paper does not make (its 1.7-2.0x is a ratio, C27); C73-C80 came later.

# ---------------------------------------------------------------- abstract
- id: C01
  section: Abstract
  claim: Sparse's overall one-step L2 is 2.5-4.6x lower than dense's.
  paper: 2.5--4.6×
  cause: 'Dense matches the paper''s error but our sparse error is lower: the paper scored yaw unwrapped, as its released code does; with yaw unwrapped sparse''s error is \SparseLtwoUnwrappedNThree / \SparseLtwoUnwrappedNFive / \SparseLtwoUnwrappedNEight and the factor \SparseDenseLtwoUnwrappedRatioRange, at the paper''s range (the released-code claim below).'
  check: {kind: range, quantity: {of: ratio, num: dense, den: sparse, field: l2.overall}, bounds: [2.5, 4.6],
          direction: {above: 1.0}, suffix: "×"}
- id: C02
  section: Abstract
  claim: Sparse has 8.6-11.1x fewer parameters than dense.
  paper: 8.6--11.1×
  check: {kind: range, quantity: {of: ratio, num: dense, den: sparse, field: params, kind: efficiency},
          bounds: [8.6, 11.1], suffix: "×"}
- id: C03
  section: Abstract
  claim: At N=5 and N=8 sparse's overall L2 is no better than no-op's (0.104 vs 0.107; 0.081 vs 0.081).
  paper: 0.104/0.107; 0.081/0.081
  cause: 'Wrapped, our sparse error is clearly below no-op''s; with yaw unwrapped as the paper scored it, sparse is \SparseLtwoUnwrappedNFive against no-op''s \NoopLtwoUnwrappedNFive and \SparseLtwoUnwrappedNEight against \NoopLtwoUnwrappedNEight, the paper''s near-equality.'
  at: [5, 8]
  seeds: [0]
  check: {kind: close, a: {of: mean, model: sparse, field: l2.overall}, b: {of: mean, model: noop, field: l2.overall},
          paper: {5: [0.104, 0.107], 8: [0.081, 0.081]}}
- id: C04
  section: Abstract
  claim: On changed objects sparse is at or barely above the no-op floor at N=5 and N=8.
  paper: 0.426/0.446; 0.466/0.470
  cause: 'Wrapped, sparse''s changed-object error is below no-op''s; with yaw unwrapped it is \SparseLtwoChangedUnwrappedNFive against \NoopLtwoChangedUnwrappedNFive and \SparseLtwoChangedUnwrappedNEight against \NoopLtwoChangedUnwrappedNEight, at the no-op floor as the paper says.'
  at: [5, 8]
  seeds: [0]
  check: {kind: close, a: {of: mean, model: sparse, field: l2.changed}, b: {of: mean, model: noop, field: l2.changed},
          paper: {5: [0.426, 0.446], 8: [0.466, 0.470]}}
- id: C05
  section: Abstract
  claim: Sparse's change-detection F1 is 0.80-0.87.
  paper: 0.80--0.87
  cause: 'At the largest count our F1 (\SparseFoneNEight) is below the paper''s range, the gate missing more movers there (recall \SparseRecallNEight).'
  check: {kind: range, quantity: {of: mean, model: sparse, field: detection.f1}, bounds: ["0.80", 0.87]}
- id: C06
  section: Abstract
  claim: Sparse's change-detection precision is 0.92-0.97.
  paper: 0.92--0.97
  tags: [no table]
  cause: 'Our precision (\SparsePrecisionRange) dips just below the paper''s range at the larger counts, a figure the paper prints no table for.'
  check: {kind: range, quantity: {of: mean, model: sparse, field: detection.precision}, bounds: [0.92, 0.97]}
- id: C07
  section: Abstract
  claim: Dense's change detection is degenerate, recall about 1.
  paper: recall ≈ 1
  tags: [no table]
  check: {kind: value, quantity: {of: mean, model: dense, field: detection.recall}, paper: "1.0"}
- id: C08
  section: Abstract
  claim: The count-invariant gate keeps 99.4 % of its F1 across object counts.
  paper: 99.4 %
  tags: [no table]
  at: all
  seeds: [0]
  check: {kind: value, quantity: {of: retention, model: sparse_invariant}, paper: 99.4}
- id: C09
  section: Abstract
  claim: In rollout, sparse compounds far less error than dense at every N and seed.
  paper: 0.373/1.241 ... (H20)
  check: {kind: ordering, lower: {of: at_end, model: sparse, field: l2.overall},
          higher: {of: at_end, model: dense, field: l2.overall}, every: seed}
- id: C10
  section: Abstract
  claim: In rollout, sparse remains worse than no-op overall at every N.
  paper: 0.373/0.277; 0.293/0.180; 0.182/0.108
  check: {kind: ordering, lower: {of: at_end, model: noop, field: l2.overall},
          higher: {of: at_end, model: sparse, field: l2.overall}, every: seed}
- id: C73
  section: Abstract
  claim: In rollout, sparse is worse than no-op overall at every horizon, at every N.
  paper: worse than no-op at every horizon
  check: {kind: ordering, lower: {of: at_end, model: noop, field: l2.overall},
          higher: {of: at_end, model: sparse, field: l2.overall}, every: horizon}
- id: C11
  section: Abstract
  claim: Planning with sparse (contact features) succeeds 0.23 ± 0.06.
  paper: 0.23 ± 0.06
  cause: 'The twenty shared layouts decide much of the rate: on our layouts sparse solves \SparseContactSuccessNThree, on the released code''s layouts our own checkpoints solve less, \SparseContactAuthorsSuccessPmNThree; the released code''s CEM warm start on our layouts gives \SparseContactWarmBestSuccessNThree.'
  requires:
    - {order: ['\SparseContactAuthorsSuccessNThree', '<', '\SparseContactSuccessNThree']}
  at: planning
  check: {kind: value, quantity: {of: mean, model: sparse_contact, field: success, kind: planning}, paper: 0.23,
          paper_sd: 0.06, paper_seeds: 3}
- id: C12
  section: Abstract
  claim: Random actions succeed 0.15.
  paper: "0.15"
  cause: 'Random actions rarely solve a layout; under the released code''s layout and action streams our environment replays the paper''s episodes and random solves \RandomAuthorsSuccessNThree (final distance \RandomAuthorsFinalDistNThree), so the paper''s rate is a lucky draw of its stream and ours an ordinary one.'
  at: planning
  seeds: [0]
  check: {kind: value, quantity: {of: mean, model: random, field: success, kind: planning}, paper: 0.15,
          episodes: 20}
- id: C13
  section: Abstract
  claim: Sparse's weakest training seed plans exactly as well as random, 0.15.
  paper: "0.15"
  cause: 'On our layouts every seed solves more than the paper''s weakest; on the released code''s layouts our weakest seed solves \SparseContactAuthorsSuccessSeedMinNThree.'
  at: planning
  check: {kind: value, quantity: {of: seed_min, model: sparse_contact, field: success, kind: planning}, paper: 0.15,
          episodes: 20}
- id: C14
  section: Abstract
  claim: Sparse's planning success is not significantly better than random's.
  paper: 0.23 vs 0.15, n.s.
  cause: 'Our random almost never solves a layout on ours (\RandomSuccessNThree, see the random claim), so sparse''s margin over it (\SparseContactSuccessNThree) is several times the paper''s; on the released code''s layout and action streams random solves \RandomAuthorsSuccessNThree and sparse \SparseContactAuthorsSuccessNThree, the paper''s pair (the released-code claim below).'
  requires:
    - {order: ['\RandomSuccessNThree', '<', '\RandomAuthorsSuccessNThree']}
  at: planning
  check: {kind: close, a: {of: mean, model: sparse_contact, field: success, kind: planning},
          b: {of: mean, model: random, field: success, kind: planning}, paper: [0.23, 0.15]}
- id: C15
  section: Abstract
  claim: Sparse is separated from dense in planning at every training seed.
  paper: 0.25/0.15/0.30 vs 0.00
  at: planning
  check: {kind: ordering, lower: {of: values, model: dense_planning, field: success, kind: planning},
          higher: {of: values, model: sparse_contact, field: success, kind: planning}, every: seed}

# ---------------------------------------------------------------- introduction
- id: C16
  section: Sec. I (introduction)
  claim: The sparse model's parameters do not depend on the object count.
  paper: independent of count
  tags: [qualified]
  disagrees: 'Table V: sparse has 6,916 / 8,452 / 10,756 parameters at N = 3 / 5 / 8'
  cause: 'The headline''s global features include every object''s pose, so the input layer grows with each object; only the count-invariant features keep the count fixed (the next claim).'
  check: {kind: constant, quantity: {of: mean, model: sparse, field: params, kind: efficiency}}
- id: C17
  section: Sec. I (introduction)
  claim: With count-invariant features, no layer is sized to the object count.
  paper: independent of count
  tags: [no table]
  check: {kind: constant, quantity: {of: mean, model: sparse_invariant, field: params, kind: efficiency}}
- id: C18
  section: Sec. I (introduction)
  claim: A dense regressor perturbs the objects that should be copied; the gate does not (unchanged-object L2).
  paper: 0.211 vs 0.001 (N=3)
  at: [3]
  seeds: [0]
  check: {kind: ordering, lower: {of: mean, model: sparse, field: l2.unchanged}, higher: {of: mean, model: dense, field: l2.unchanged}}

# ---------------------------------------------------------------- Sec. V, prediction
- id: C19
  section: Sec. V (prediction)
  claim: Sparse's overall L2 is below no-op's at N=5 and N=8 (3 seeds).
  paper: 0.101 vs 0.107; 0.071 vs 0.081
  at: [5, 8]
  check: {kind: ordering, lower: {of: mean, model: sparse, field: l2.overall}, higher: {of: mean, model: noop, field: l2.overall}}
- id: C20
  section: Sec. V (prediction)
  claim: The gate takes unchanged-object error from dense's 0.211 to 0.001 at N=3.
  paper: "0.001"
  at: [3]
  seeds: [0]
  check: {kind: value, quantity: {of: mean, model: sparse, field: l2.unchanged}, paper: 0.001}
- id: C21
  section: Sec. V (prediction)
  claim: "The operation-count advantage erodes with N: dense / sparse FLOPs from 3.8x to 1.1x."
  paper: 3.8× to 1.1×
  check: {kind: all, checks: [
          {kind: monotone, sweep: {of: counts, quantity: {of: ratio, num: dense, den: sparse, field: flops, kind: efficiency}},
           direction: decreasing, at: all},
          {kind: range, quantity: {of: ratio, num: dense, den: sparse, field: flops, kind: efficiency}, bounds: [1.1, 3.8],
           suffix: "×"}]}
- id: C78
  section: Sec. V (prediction)
  claim: Dense is faster per call than sparse (about 5x), an ordering of wall time.
  paper: 0.19/0.04 ms ...
  tags: [timed]
  check: {kind: all, checks: [
          {kind: ordering, lower: {of: mean, model: dense, field: latency_ms.median, kind: latency},
           higher: {of: mean, model: sparse, field: latency_ms.median, kind: latency}},
          {kind: value, quantity: {of: ratio, num: sparse, den: dense, field: latency_ms.median, kind: latency}, paper: 5}]}
- id: C80
  section: Sec. V (prediction)
  claim: A dense-interaction control restores a margin of about 12x at N=8.
  paper: ≈ 12×
  tags: [no table]
  check: {kind: none, why: "the paper never defines the dense-interaction control, so no model of ours is it"}

# ---------------------------------------------------------------- Sec. VI, why it wins (seed 0)
- id: C22
  section: Sec. VI (why it wins)
  claim: At matched parameters, sparse's overall L2 is 3-5x lower than dense's.
  paper: 3--5×
  cause: 'As for the headline factor, our wrapped-yaw sparse error is lower than the paper''s, so sparse beats the matched dense by more (\SparseDenseMatchedLtwoRatioRange).'
  seeds: [0]
  check: {kind: ratio, num: {of: mean, model: dense_matched, field: l2.overall}, den: {of: mean, model: sparse, field: l2.overall},
          bounds: [3, 5]}
- id: C23
  section: Sec. VI (why it wins)
  claim: At matched parameters, sparse's F1 is higher than dense's at every N.
  paper: 0.885/0.538 ...
  seeds: [0]
  check: {kind: ordering, lower: {of: mean, model: dense_matched, field: detection.f1},
          higher: {of: mean, model: sparse, field: detection.f1}}
- id: C24
  section: Sec. VI (why it wins)
  claim: The oc rungs match sparse's parameter count within 0.04 %.
  paper: "< 0.04 %"
  tags: [no table]
  cause: 'Our oc rungs take the integer hidden width whose parameter count is closest to sparse''s; at five objects none comes closer than \OcParamMismatchNFive.'
  seeds: [0]
  check: {kind: range, quantity: {of: oc_param_mismatch}, bounds: [0.0, 0.04], suffix: " %"}
- id: C25
  section: Sec. VI (why it wins)
  claim: Featurisation (dense to oc-abs) takes 35-47 % off dense's L2 (1 - oc-abs / dense).
  paper: 35--47 %
  seeds: [0]
  check: {kind: range, quantity: {of: reduction, model: oc_abs, base: dense}, bounds: [35, 47], suffix: " %"}
- id: C26
  section: Sec. VI (why it wins)
  claim: The residual step (oc-abs to oc-res) lowers L2 a little further.
  paper: residual > featurisation
  seeds: [0]
  check: {kind: ordering, lower: {of: mean, model: oc_res, field: l2.overall}, higher: {of: mean, model: oc_abs, field: l2.overall}}
- id: C27
  section: Sec. VI (why it wins)
  claim: The gate is the largest single step of the ladder (as a ratio of L2), oc-res / sparse 1.7-2.0x.
  paper: 1.7--2.0×
  disagrees: 'Table II, N=5: oc-res / sparse = 0.171 / 0.104 = 1.64, below the text''s 1.7'
  cause: 'In our ladder the always-applied residual, not the gate, takes the largest step (oc-abs over oc-res \OcResOcAbsLtwoRatioRange, against the gate''s \SparseOcResLtwoRatioRange and featurisation''s \OcAbsDenseLtwoRatioRange): the residual alone nearly stills the unchanged objects (\OcAbsLtwoUnchangedNThree to \OcResLtwoUnchangedNThree at the smallest count), where the paper''s residual rung left most of their error, so little is left for the gate to remove.'
  requires:
    - {order: ['\SparseOcResLtwoRatioNThree', '<', '\OcResOcAbsLtwoRatioNThree']}
    - {order: ['\SparseOcResLtwoRatioNFive', '<', '\OcResOcAbsLtwoRatioNFive']}
    - {order: ['\SparseOcResLtwoRatioNEight', '<', '\OcResOcAbsLtwoRatioNEight']}
  seeds: [0]
  check: {kind: all, checks: [
          {kind: ordering, lower: {of: ratio, num: dense, den: oc_abs, field: l2.overall},
           higher: {of: ratio, num: oc_res, den: sparse, field: l2.overall}},
          {kind: ordering, lower: {of: ratio, num: oc_abs, den: oc_res, field: l2.overall},
           higher: {of: ratio, num: oc_res, den: sparse, field: l2.overall}},
          {kind: range, quantity: {of: ratio, num: oc_res, den: sparse, field: l2.overall}, bounds: [1.7, "2.0"],
           suffix: "×"}]}
- id: C74
  section: Sec. VI (why it wins)
  claim: "The ladder's overall L2 falls rung by rung: dense, oc-abs, oc-res, sparse."
  paper: 0.367 → 0.239 → 0.221 → 0.116 ...
  seeds: [0]
  check: {kind: monotone, sweep: {of: ladder, models: [dense, oc_abs, oc_res, sparse], field: l2.overall},
          direction: decreasing, every: step}
- id: C29
  section: Sec. VI (why it wins)
  claim: The gate is the only rung that reaches below no-op (sparse below no-op).
  paper: 0.116 vs 0.128 ...
  disagrees: 'Table II, N=8: sparse 0.081 equals no-op 0.081'
  seeds: [0]
  check: {kind: ordering, lower: {of: mean, model: sparse, field: l2.overall}, higher: {of: mean, model: noop, field: l2.overall}}
- id: C30
  section: Sec. VI (why it wins)
  claim: No ungated rung reaches no-op (oc-res above no-op).
  paper: 0.221 vs 0.128 ...
  seeds: [0]
  check: {kind: ordering, lower: {of: mean, model: noop, field: l2.overall}, higher: {of: mean, model: oc_res, field: l2.overall}}
- id: C31
  section: Sec. VI (why it wins)
  claim: The ungated rungs share one F1 (their thresholded masks are identical).
  paper: 0.538/0.388/0.294
  seeds: [0]
  check: {kind: close, a: {of: mean, model: dense, field: detection.f1}, b: {of: mean, model: oc_res, field: detection.f1},
          paper: {3: [0.538, 0.538], 5: [0.388, 0.388], 8: [0.294, 0.294]}}
- id: C32
  section: Sec. VI (why it wins)
  claim: "The unchanged-object error falls rung by rung: dense, oc-abs, oc-res, sparse (0.211, 0.111, 0.086, 0.001 at N=3)."
  paper: 0.211 → 0.001
  at: [3]
  seeds: [0]
  check: {kind: monotone, sweep: {of: ladder, models: [dense, oc_abs, oc_res, sparse], field: l2.unchanged},
          direction: decreasing, every: step}
- id: C33
  section: Sec. VI (why it wins)
  claim: Over the paper's deadband range (1-10 mm), dense's precision rises (modestly) before its recall collapses.
  paper: rises modestly
  tags: [no table]
  cause: 'Dense regresses absolute poses, so its predicted step is large on every object and precision stays at its base rate over the paper''s range of taus (\DensePrecisionNThree at the smallest count); the extended sweep of the deadband figure shows it rising only where recall has collapsed.'
  check: {kind: monotone, sweep: {of: deadband, model: dense, field: precision, taus: [1.0e-3, 1.0e-2]}, direction: increasing}
- id: C34
  section: Sec. VI (why it wins)
  claim: "Over the paper's deadband range (1-10 mm) dense's recall collapses: at 10 mm it keeps less than half of its recall at 1 mm."
  paper: collapses
  tags: [no table]
  cause: 'Dense''s predicted step is large on every object (the precision claim above), so a deadband of up to a centimetre removes almost none of the changes it predicts and its recall stays where the change threshold leaves it; recall collapses only at taus of several centimetres (the extended sweep of the deadband figure).'
  check: {kind: range, quantity: {of: deadband_share, model: dense, field: recall, taus: [1.0e-3, 1.0e-2]}, bounds: [0, 0.5]}
- id: C35
  section: Sec. VI (why it wins)
  claim: "The F1 gap survives the deadband: dense's best F1 over 1-10 mm stays below sparse's."
  paper: gap survives
  tags: [no table]
  check: {kind: ordering, lower: {of: best_deadband, model: dense, taus: [1.0e-3, 1.0e-2]}, higher: {of: mean, model: sparse, field: detection.f1}}
- id: C77
  section: Sec. VI (why it wins)
  claim: The deadband narrows the F1 gap (dense's best F1 over 1-10 mm above its F1 at the change threshold).
  paper: the gap narrows
  tags: [no table]
  cause: 'As for the recall claim above, a deadband of up to a centimetre removes almost none of the changes dense predicts, its predicted step being large on every object, so its F1 stays where the change threshold leaves it (\DenseFoneNThree at the smallest count).'
  requires:
    - {claim: C34, verdict: not reproduced}
  check: {kind: ordering, lower: {of: mean, model: dense, field: detection.f1},
          higher: {of: best_deadband, model: dense, taus: [1.0e-3, 1.0e-2]}}
- id: C36
  section: Sec. VI (why it wins)
  claim: The oracle gate barely moves changed-object L2 (the bottleneck is delta regression).
  paper: 0.312/0.314 ...
  seeds: [0]
  check: {kind: close, a: {of: mean, model: sparse, field: l2.changed}, b: {of: mean, model: sparse, field: oracle_gate.l2_changed},
          paper: {3: [0.312, 0.314], 5: [0.426, 0.432], 8: [0.466, 0.474]}}

# ---------------------------------------------------------------- Sec. VII, world model
- id: C37
  section: Sec. VII (world model)
  claim: At horizon 20 sparse is 3.4-6.4x better than dense (ratio of means).
  paper: 3.4--6.4×
  disagrees: 'Table III, N=3: dense / sparse of its means is 1.241 / 0.373 = 3.33, its ratio column prints 3.4'
  cause: 'Sparse''s rollout runs away: its delta head overshoots the true step (\SparseStepRatioHeldoutHardNThree on held-out hard steps, \SparseStepRatioHeldoutOtherNThree on the other steps, which it never trains on) and \SparseOffTableShareNThree of its predicted boxes are off the table at the last horizon; trained on every transition, the variant sparse\_all leaves \SparseAllOffTableShareNThree off the table (rollout diagnosis).'
  check: {kind: ratio, num: {of: mean_at_end, model: dense, field: l2.overall}, den: {of: mean_at_end, model: sparse, field: l2.overall},
          bounds: [3.4, 6.4]}
- id: C38
  section: Sec. VII (world model)
  claim: At horizon 20 sparse hugs the no-op floor.
  paper: 0.373 vs 0.277 ...
  tags: [retracted]
  disagrees: 'Table III: sparse 0.373 / 0.293 / 0.182 against no-op 0.277 / 0.180 / 0.108 at horizon 20'
  cause: 'As the paper itself says, sparse is worse than no-op in closed loop (\SparseRolloutLtwoNThree against \NoopRolloutLtwoNThree).'
  check: {kind: close, a: {of: mean_at_end, model: sparse, field: l2.overall}, b: {of: mean_at_end, model: noop, field: l2.overall},
          paper: ["0.00", "0.00"], contrast: {of: mean_at_end, model: noop, field: l2.overall}}
- id: C39
  section: Sec. VII (world model)
  claim: On movers at horizon 20 sparse is at roughly no-op quality.
  paper: 0.61/0.58; 0.71/0.68; 0.74/0.73
  cause: 'Sparse''s movers run away in translation (\SparseRolloutMoverTranslationNThree against no-op''s \NoopRolloutMoverTranslationNThree) and err more in yaw (\SparseRolloutMoverYawNThree against \NoopRolloutMoverYawNThree): the delta head is undertrained in xy, yaw carrying \DeltaTargetYawShareNThree of its squared-error target, and it never sees the non-hard steps that hold \HeldoutOtherChangedShareNThree of the changed slots the rollout meets; trained on every transition the translation falls to \SparseAllRolloutMoverTranslationNThree while the yaw error stays (\SparseAllRolloutMoverYawNThree).'
  check: {kind: close, a: {of: mean_at_end, model: sparse, field: l2.mover}, b: {of: mean_at_end, model: noop, field: l2.mover},
          paper: {3: [0.61, 0.58], 5: [0.71, 0.68], 8: [0.74, 0.73]}}
- id: C40
  section: Sec. VII (world model)
  claim: In rollout, sparse's error on objects that never moved is near zero.
  paper: near 0
  tags: [qualified, no table]
  cause: 'Objects that never move still drift in closed loop: the gate fires on \SparseGateUnchangedClosedNThree of unchanged objects (\SparseGateUnchangedOnestepNThree teacher-forced, so not a gate defect) and each firing adds the overshooting delta; the runaway tail (rollout diagnosis) does the rest.'
  check: {kind: value, quantity: {of: mean_at_end, model: sparse, field: l2.static}, paper: 0,
          contrast: {of: mean_at_end, model: sparse, field: l2.overall}}
- id: C41
  section: Sec. VII (world model)
  claim: Dense drifts, its rollout error growing with the horizon.
  paper: dense drifts
  tags: [no table]
  check: {kind: monotone, sweep: {of: horizon, model: dense, field: l2.overall}, direction: increasing}
- id: C42
  section: Sec. VII (world model)
  claim: "Transfer: off-diagonal F1 is about the diagonal's (0.827 vs 0.832)."
  paper: 0.827 vs 0.832
  tags: [no table]
  at: all
  seeds: [0]
  check: {kind: close, a: {of: transfer_mean, model: sparse_invariant, diagonal: false},
          b: {of: transfer_mean, model: sparse_invariant, diagonal: true}, paper: [0.827, 0.832]}
- id: C43
  section: Sec. VII (world model)
  claim: The dense monolith cannot run at another object count.
  paper: cannot run
  tags: [no table]
  at: all
  check: {kind: value, quantity: {of: transfer_runs, model: dense}, paper: 0}
- id: C44
  section: Sec. VII (world model)
  claim: With 25 % of the train episodes sparse reaches about 90 % of its full-data F1.
  paper: ≈ 90 %
  tags: [no table]
  at: [3]
  seeds: [0]
  check: {kind: value, quantity: {of: percent_of, name: sparse_frac0.25, base: sparse}, paper: 90}
- id: C45
  section: Sec. VII (world model)
  claim: Sparse beats dense at every data budget (F1), while dense stays flat.
  paper: beats dense at every budget; dense flat
  tags: [no table]
  at: [3]
  seeds: [0]
  check: {kind: all, checks: [
          {kind: ordering, lower: {of: mean, model: dense_frac0.1, field: detection.f1}, higher: {of: mean, model: sparse_frac0.1, field: detection.f1}},
          {kind: ordering, lower: {of: mean, model: dense_frac0.25, field: detection.f1}, higher: {of: mean, model: sparse_frac0.25, field: detection.f1}},
          {kind: ordering, lower: {of: mean, model: dense_frac0.5, field: detection.f1}, higher: {of: mean, model: sparse_frac0.5, field: detection.f1}},
          {kind: ordering, lower: {of: mean, model: dense, field: detection.f1}, higher: {of: mean, model: sparse, field: detection.f1}},
          {kind: monotone, sweep: {of: fractions, base: dense}, direction: flat}]}
- id: C46
  section: Sec. VII (world model)
  claim: "Sparse is more sample-efficient than dense: with a tenth of the train episodes its F1 beats dense's with all of them."
  paper: more sample-efficient
  tags: [no table]
  at: [3]
  seeds: [0]
  check: {kind: ordering, lower: {of: mean, model: dense, field: detection.f1}, higher: {of: mean, model: sparse_frac0.1, field: detection.f1}}

# ---------------------------------------------------------------- Sec. VIII, planning
- id: C47
  section: Sec. VIII (planning)
  claim: With the true simulator the planner solves every episode.
  paper: "1.00"
  at: planning
  seeds: [0]
  check: {kind: value, quantity: {of: mean, model: oracle, field: success, kind: planning}, paper: "1.00", episodes: 10}
- id: C48
  section: Sec. VIII (planning)
  claim: The oracle needs about 11 steps per solved episode.
  paper: ≈ 11
  at: planning
  seeds: [0]
  check: {kind: value, quantity: {of: mean, model: oracle, field: steps_success, kind: planning}, paper: 11}
- id: C49
  section: Sec. VIII (planning)
  claim: The scripted controller solves 0.95 of the episodes.
  paper: "0.95"
  at: planning
  seeds: [0]
  check: {kind: value, quantity: {of: mean, model: scripted, field: success, kind: planning}, paper: 0.95, episodes: 20}
- id: C50
  section: Sec. VIII (planning)
  claim: Round 1, the prediction-trained sparse model solves nothing.
  paper: "0.00"
  cause: 'On our layouts, which start the target box closer to the goal (\SparseRoundOneInitialDistNThree against \RandomAuthorsInitialDistNThree on the released code''s), a round-one seed solves an episode now and then (\SparseRoundOneSuccessNThree on average).'
  at: planning
  check: {kind: value, quantity: {of: seed_max, model: sparse_round1, field: success, kind: planning}, paper: "0.00",
          episodes: 20, contrast: {of: mean, model: sparse_contact, field: success, kind: planning}}
- id: C51
  section: Sec. VIII (planning)
  claim: Round 1, the prediction-trained dense model solves nothing.
  paper: "0.00"
  at: planning
  check: {kind: value, quantity: {of: seed_max, model: dense_round1, field: success, kind: planning}, paper: "0.00",
          episodes: 20, contrast: {of: mean, model: sparse_contact, field: success, kind: planning}}
- id: C52
  section: Sec. VIII (planning)
  claim: Round 1's learned models plan worse than random.
  paper: 0.00 vs 0.15
  cause: 'Our random almost never solves a layout on ours (\RandomSuccessNThree, see the random claim), so round one''s occasional successes (\SparseRoundOneSuccessNThree) put it above random.'
  at: planning
  check: {kind: ordering, lower: {of: mean, model: sparse_round1, field: success, kind: planning},
          higher: {of: mean, model: random, field: success, kind: planning}}
- id: C53
  section: Sec. VIII (planning)
  claim: Contact features and diverse data take sparse from 0.00 to 0.23 success.
  paper: +0.23
  cause: 'The gain is larger because sparse (contact) solves more on our layouts than the paper''s did (see the success claim).'
  at: planning
  check: {kind: value, quantity: {of: difference, a: sparse_contact, b: sparse_round1, field: success, kind: planning},
          paper: 0.23, direction: {above: 0.0}}
- id: C54
  section: Sec. VIII (planning)
  claim: Round 2 halves sparse's final distance.
  paper: halves
  tags: [no table]
  cause: 'Round two more than halves the final distance (\SparseContactSparseRoundOneFinalDistRatioNThree) because it succeeds more often on our layouts.'
  at: planning
  check: {kind: value, quantity: {of: ratio, num: sparse_round1, den: sparse_contact, field: final_distance, kind: planning},
          paper: 2}
- id: C55
  section: Sec. VIII (planning)
  claim: Dense trained on diverse data still solves nothing, at every seed.
  paper: 0.00 at every seed
  cause: 'One dense seed solves a single episode (\DensePlanningSuccessSeedMaxNThree); dense otherwise leaves the target box near where it starts.'
  at: planning
  check: {kind: value, quantity: {of: seed_max, model: dense_planning, field: success, kind: planning}, paper: "0.00",
          episodes: 20, contrast: {of: mean, model: sparse_contact, field: success, kind: planning}}
- id: C56
  section: Sec. VIII (planning)
  claim: Sparse (contact) ends 0.204 ± 0.019 m from the goal.
  paper: 0.204 ± 0.019
  cause: 'Sparse (contact) succeeds more often on our layouts, and the target box starts closer to the goal on them (\SparseContactInitialDistNThree against \SparseContactAuthorsInitialDistNThree on the released code''s).'
  at: planning
  check: {kind: value, quantity: {of: mean, model: sparse_contact, field: final_distance, kind: planning}, paper: 0.204,
          paper_sd: 0.019, paper_seeds: 3}
- id: C57
  section: Sec. VIII (planning)
  claim: Random ends 0.281 m from the goal.
  paper: "0.281"
  at: planning
  seeds: [0]
  check: {kind: value, quantity: {of: mean, model: random, field: final_distance, kind: planning}, paper: 0.281}
- id: C58
  section: Sec. VIII (planning)
  claim: Dense (diverse data) ends 0.318 ± 0.021 m from the goal.
  paper: 0.318 ± 0.021
  cause: 'Dense leaves the target box about where it starts: its final distance is the layouts'' mean initial distance (\DensePlanningInitialDistNThree), which is shorter on our layouts than on the released code''s (\SparseContactAuthorsInitialDistNThree).'
  at: planning
  check: {kind: value, quantity: {of: mean, model: dense_planning, field: final_distance, kind: planning}, paper: 0.318,
          paper_sd: 0.021, paper_seeds: 3}
- id: C59
  section: Sec. VIII (planning)
  claim: Sparse (contact) is significantly separated from dense in planning success.
  paper: separated
  tags: [no table]
  at: planning
  check: {kind: significance, test: stratified, expect: significant, alternative: greater,
          a: {of: episodes, model: sparse_contact, field: success}, b: {of: episodes, model: dense_planning, field: success}}

# ---------------------------------------------------------------- Sec. IX, limitations
- id: C60
  section: Sec. IX (limitations)
  claim: Sparse plans well below the scripted controller.
  paper: 0.23 vs 0.95
  at: planning
  check: {kind: significance, test: stratified, expect: significant, alternative: less,
          a: {of: episodes, model: sparse_contact, field: success}, b: {of: episodes, model: scripted, field: success}}
- id: C79
  section: Sec. VIII (planning)
  claim: "Round one's cause: on the planner's no-contact states the prediction-trained dense hallucinates 5-10 cm of motion (its mean predicted box step, in metres)."
  paper: 5--10 cm
  tags: [no table]
  cause: 'Our prediction-trained dense invents more motion there than the paper''s range (\DenseRoundOneNoContactStepNThree m a box and step, where sparse''s round one invents \SparseRoundOneNoContactStepNThree); retrained on the planning data (round two) it invents less, \DensePlanningNoContactStepNThree, still above sparse''s \SparseContactNoContactStepNThree.'
  requires:
    - {order: ['\SparseRoundOneNoContactStepNThree', '<', '\DenseRoundOneNoContactStepNThree']}
    - {order: ['\DensePlanningNoContactStepNThree', '<', '\DenseRoundOneNoContactStepNThree']}
    - {order: ['\SparseContactNoContactStepNThree', '<', '\DensePlanningNoContactStepNThree']}
  at: planning
  check: {kind: range, quantity: {of: mean, model: dense_round1, field: no_contact.pred_xy_mean, kind: nocontact},
          bounds: [0.05, "0.10"]}

# ---------------------------------------------------------------- appendices
- id: C61
  section: App. C (efficiency)
  claim: Sparse has 6,916 / 8,452 / 10,756 parameters.
  paper: 6916/8452/10756
  check: {kind: value, quantity: {of: mean, model: sparse, field: params, kind: efficiency},
          paper: {3: 6916, 5: 8452, 8: 10756}}
- id: C62
  section: App. C (efficiency)
  claim: Dense has 76,809 / 82,959 / 92,184 parameters.
  paper: 76809/82959/92184
  check: {kind: value, quantity: {of: mean, model: dense, field: params, kind: efficiency},
          paper: {3: 76809, 5: 82959, 8: 92184}}
- id: C63
  section: App. C (efficiency)
  claim: "Forward FLOPs at batch 1: sparse 39,936 / 81,920 / 167,936."
  paper: 39936/81920/167936
  check: {kind: value, quantity: {of: mean, model: sparse, field: flops, kind: efficiency},
          paper: {3: 39936, 5: 81920, 8: 167936}}
- id: C64
  section: App. D (sparsity ablation)
  claim: Raising lambda_s raises the gate's precision (0.94 to 0.97).
  paper: 0.941 → 0.965
  at: [3]
  seeds: [0]
  check: {kind: monotone, sweep: {of: ablation, field: detection.precision}, direction: increasing}
- id: C65
  section: App. D (sparsity ablation)
  claim: Raising lambda_s lowers the gate's recall (0.81 to 0.71).
  paper: 0.814 → 0.705
  at: [3]
  seeds: [0]
  check: {kind: monotone, sweep: {of: ablation, field: detection.recall}, direction: decreasing}
- id: C66
  section: App. D (sparsity ablation)
  claim: Over the lambda_s sweep the pose error is essentially flat.
  paper: 0.146 → 0.143
  at: [3]
  seeds: [0]
  check: {kind: close, a: {of: mean, model: sparse_ls0, field: l2.overall}, b: {of: mean, model: sparse_ls1, field: l2.overall},
          paper: [0.146, 0.143]}
- id: C76
  section: App. D (sparsity ablation)
  claim: Over the lambda_s sweep F1 degrades only gently (0.873 to 0.815).
  paper: 0.873 → 0.815
  at: [3]
  seeds: [0]
  check: {kind: close, a: {of: mean, model: sparse_ls0, field: detection.f1}, b: {of: mean, model: sparse_ls1, field: detection.f1},
          paper: [0.873, 0.815]}
- id: C67
  section: App. E (parameter-matched dense)
  claim: At matched parameters sparse wins on overall L2 at every count.
  paper: 0.116 vs 0.363 ...
  seeds: [0]
  check: {kind: ordering, lower: {of: mean, model: sparse, field: l2.overall},
          higher: {of: mean, model: dense_matched, field: l2.overall}}
- id: C75
  section: App. E (parameter-matched dense)
  claim: Shrinking dense to sparse's budget does not help it (dense-matched L2 about dense's).
  paper: 0.363 vs 0.367 ...
  seeds: [0]
  check: {kind: close, a: {of: mean, model: dense_matched, field: l2.overall}, b: {of: mean, model: dense, field: l2.overall},
          paper: {3: [0.363, 0.367], 5: [0.363, 0.318], 8: [0.415, 0.354]}}
- id: C68
  section: App. F (oracle gate)
  claim: The oracle gate does not lower changed-object L2 below the predicted gate's.
  paper: 0.314 vs 0.312 ...
  cause: 'The two gates differ by less than a seed''s noise at the smallest count (oracle \SparseOracleLtwoChangedNThree against predicted \SparseLtwoChangedNThree).'
  seeds: [0]
  check: {kind: ordering, lower: {of: mean, model: sparse, field: l2.changed},
          higher: {of: mean, model: sparse, field: oracle_gate.l2_changed}}
- id: C69
  section: App. G (per-seed planning)
  claim: Sparse's margin over random holds on average (not at its weakest seed).
  paper: 0.23 vs 0.15
  at: planning
  check: {kind: ordering, lower: {of: mean, model: random, field: success, kind: planning},
          higher: {of: mean, model: sparse_contact, field: success, kind: planning}}

# ---------------------------------------------------------------- under the released code's definitions
- id: C70
  section: Abstract
  claim: "Under the released code's layout and action streams: sparse's planning success is not significantly better than random's."
  paper: 0.23 vs 0.15, n.s.
  at: planning
  check: {kind: close, a: {of: mean, model: sparse_contact_authors, field: success, kind: planning},
          b: {of: mean, model: random_authors, field: success, kind: planning}, paper: [0.23, 0.15]}
- id: C71
  section: Abstract
  claim: "Under the released code's one-step metric (yaw unwrapped): sparse's overall L2 is 2.5-4.6x lower than dense's."
  paper: 2.5--4.6×
  cause: 'Under the released code''s convention our factor (\SparseDenseLtwoUnwrappedRatioRange) starts just below the paper''s range at the smallest count, where our unwrapped sparse error (\SparseLtwoUnwrappedNThree) is a little above the paper''s, within its spread over seeds.'
  check: {kind: range, quantity: {of: ratio, num: dense, den: sparse, field: l2_unwrapped_yaw.overall}, bounds: [2.5, 4.6],
          direction: {above: 1.0}, suffix: "×"}
- id: C72
  section: Abstract
  claim: Sparse's delta regression is at roughly no-op quality on the objects that change (changed-object L2).
  paper: roughly no-op quality
  cause: 'Sparse moves a changed box \SparseOnestepMoverTranslationNThree from where it lands against no-op''s \NoopOnestepMoverTranslationNThree: its delta head is undertrained in xy (on the train split its xy error is \SparseTrainXYErrorOverZeroNThree that of predicting no motion) because yaw carries \DeltaTargetYawShareNThree of the squared-error target; trained to convergence (sparse\_converged) it reaches \SparseConvergedOnestepMoverTranslationNThree.'
  seeds: [0]
  check: {kind: close, a: {of: mean, model: sparse, field: l2.changed}, b: {of: mean, model: noop, field: l2.changed},
          paper: {3: [0.312, 0.348], 5: [0.426, 0.446], 8: [0.466, 0.470]}}
