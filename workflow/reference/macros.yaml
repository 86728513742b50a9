# The macros of numbers.tex (swm/results/macros.py, which spells the macros of the study's sweeps),
# as data in the claims ledger's vocabulary (a quantity of swm/results/quantities.py): each entry
# {name, format, quantity, ranged (also ...Min, ...Max, ...Range over N), percent (the quantity
# times 100)}, its format one of swm.results.macros.FORMATS (or pm, ratepm: mean ± std over seeds);
# learned: a planning condition's macro only of the conditions played per training seed.
# A group {each: MODELS, macros: [...]} is each of its entries per model, model-major: the model's
# macro stem stands for {Model} in the name and the model is the quantity's model.

# per N (config objects): each macro set's, in this order (what a set reads: its declaration,
# MACROS in swm/render/)
per_n:
  paper:
    # headline and abstract
    - {name: SparseDenseLtwoRatio, format: times, ranged: true, quantity: {of: ratio, num: dense, den: sparse, field: l2.overall}}
    - {name: SparseDenseLtwoUnwrappedRatio, format: times, ranged: true, quantity: {of: ratio, num: dense, den: sparse, field: l2_unwrapped_yaw.overall}}
    - {name: SparseDenseParamsRatio, format: times, ranged: true, quantity: {of: ratio, num: dense, den: sparse, field: params, kind: efficiency}}
    - {name: SparseFone, format: value, ranged: true, quantity: {of: mean, model: sparse, field: detection.f1}}
    - {name: SparseFonePm, format: pm, quantity: {of: values, model: sparse, field: detection.f1}}
    - {name: SparsePrecision, format: value, ranged: true, quantity: {of: mean, model: sparse, field: detection.precision}}
    - {name: SparseRecall, format: value, ranged: true, quantity: {of: mean, model: sparse, field: detection.recall}}
    - each: [dense]
      macros:
        - {name: "{Model}Fone", format: value, quantity: {of: mean, field: detection.f1}}
        - {name: "{Model}Precision", format: value, quantity: {of: mean, field: detection.precision}}
        - {name: "{Model}Recall", format: value, quantity: {of: mean, field: detection.recall}}
    # sparse vs no-op, overall and on the objects that move (not the models' display order: numbers.tex keeps its own)
    - each: [sparse, dense, dense_residual, dense_matched, oc_abs, oc_res, noop]
      macros:
        - {name: "{Model}Ltwo", format: value, quantity: {of: mean, field: l2.overall}}
    - each: [sparse, dense]
      macros:
        - {name: "{Model}LtwoPm", format: pm, quantity: {of: values, field: l2.overall}}
    - each: [sparse, noop]
      macros:
        - {name: "{Model}LtwoChanged", format: value, quantity: {of: mean, field: l2.changed}}
    - {name: SparseOracleLtwoChanged, format: value, quantity: {of: mean, model: sparse, field: oracle_gate.l2_changed}}
    # the same errors with the yaw difference left unwrapped, as the released code computed them
    - each: [sparse, dense, noop]
      macros:
        - {name: "{Model}LtwoUnwrapped", format: value, quantity: {of: mean, field: l2_unwrapped_yaw.overall}}
        - {name: "{Model}LtwoChangedUnwrapped", format: value, quantity: {of: mean, field: l2_unwrapped_yaw.changed}}
    # the ladder's unchanged-object column, rung by rung
    - each: [dense, dense_residual, oc_abs, oc_res, sparse]
      macros:
        - {name: "{Model}LtwoUnchanged", format: value, quantity: {of: mean, field: l2.unchanged}}
    # the ladder's steps: the gate, the featurisation, the residual
    - {name: SparseOcResLtwoRatio, format: times, ranged: true, quantity: {of: ratio, num: oc_res, den: sparse, field: l2.overall}}
    - {name: OcAbsDenseLtwoRatio, format: times, ranged: true, quantity: {of: ratio, num: dense, den: oc_abs, field: l2.overall}}
    - {name: OcResOcAbsLtwoRatio, format: times, ranged: true, quantity: {of: ratio, num: oc_abs, den: oc_res, field: l2.overall}}
    - {name: FeaturisationShare, format: percent, ranged: true, quantity: {of: gap_share, upper: dense, lower: oc_abs}}
    - {name: ResidualShare, format: percent, ranged: true, quantity: {of: gap_share, upper: oc_abs, lower: oc_res}}
    - {name: GateShare, format: percent, ranged: true, quantity: {of: gap_share, upper: oc_res, lower: sparse}}
    - {name: OcParamMismatch, format: percent2, ranged: true, quantity: {of: oc_param_mismatch}}
    - {name: DenseResidualDenseLtwoRatio, format: times, ranged: true, quantity: {of: ratio, num: dense, den: dense_residual, field: l2.overall}}
    # parameter-matched dense
    - {name: SparseDenseMatchedLtwoRatio, format: times, ranged: true, quantity: {of: ratio, num: dense_matched, den: sparse, field: l2.overall}}
    - {name: DenseMatchedFone, format: value, quantity: {of: mean, model: dense_matched, field: detection.f1}}
    # efficiency
    - {name: SparseDenseFlopsRatio, format: times, ranged: true, quantity: {of: ratio, num: dense, den: sparse, field: flops, kind: efficiency}}
    - each: [sparse, dense]
      macros:
        - {name: "{Model}Params", format: count, quantity: {of: mean, field: params, kind: efficiency}}
        - {name: "{Model}Flops", format: count, quantity: {of: mean, field: flops, kind: efficiency}}
    # planning: the box step a model predicts on the planner's no-contact states, where nothing
    # moves: the prediction-trained models (round one) and Table IV's contact-trained pair
    - each: [dense_round1, sparse_round1, dense_planning, sparse_contact]
      macros:
        - {name: "{Model}NoContactStep", format: value, quantity: {of: mean, field: no_contact.pred_xy_mean, kind: nocontact}}
    # rollout at the last horizon: sparse against dense and against no-op, overall and on movers
    - {name: SparseDenseRolloutRatio, format: times, ranged: true, quantity: {of: ratio_at_end, num: dense, den: sparse}}
    - each: [sparse, dense, noop]
      macros:
        - {name: "{Model}RolloutLtwo", format: value, quantity: {of: mean_at_end, field: l2.overall}}
    - {name: SparseRolloutLtwoPm, format: pm, quantity: {of: at_end, model: sparse, field: l2.overall}}
    - each: [sparse, noop]
      macros:
        - {name: "{Model}RolloutMover", format: value, quantity: {of: mean_at_end, field: l2.mover}}
  # the rollout diagnosis (swm/render/diagnosis.py), not the paper's
  rollout_diagnosis:
    # closed loop at the last horizon, mean over seeds: the error's parts (also no-op's), the variants' L2
    # (sparse's and no-op's are the paper set's, from the rollout files), and for sparse and the variants the 95th
    # percentile, the oracle-gate L2, the off-table share (percent) with either gate, the gate's rates, the gated
    # object's distance to the pusher, the predicted step (median, 99th percentile) and the share of fed-back yaws
    # outside [-pi, pi)
    - each: [sparse, sparse_converged, sparse_all, noop]
      macros:
        - {name: "{Model}RolloutTranslation", format: value, quantity: {of: last_mean, field: closed_loop.translation.overall}}
        - {name: "{Model}RolloutYaw", format: value, quantity: {of: last_mean, field: closed_loop.yaw.overall}}
        - {name: "{Model}RolloutMoverTranslation", format: value, quantity: {of: last_mean, field: closed_loop.translation.mover}}
        - {name: "{Model}RolloutMoverYaw", format: value, quantity: {of: last_mean, field: closed_loop.yaw.mover}}
    - each: [sparse_converged, sparse_all]
      macros:
        - {name: "{Model}RolloutLtwo", format: value, quantity: {of: last_mean, field: closed_loop.l2.overall}}
    - each: [sparse, sparse_converged, sparse_all]
      macros:
        - {name: "{Model}RolloutTranslationPNinetyFive", format: value, quantity: {of: last_mean, field: closed_loop.translation.p95}}
        - {name: "{Model}OracleRolloutLtwo", format: value, quantity: {of: last_mean, field: oracle_gate.l2.overall}}
        - {name: "{Model}OffTableShare", format: percent, percent: true, quantity: {of: last_mean, field: closed_loop.off_table}}
        - {name: "{Model}OracleOffTableShare", format: percent, percent: true, quantity: {of: last_mean, field: oracle_gate.off_table}}
        - {name: "{Model}GateChangedClosed", format: rate, quantity: {of: last_mean, field: closed_loop.gate.changed}}
        - {name: "{Model}GateChangedOnestep", format: rate, quantity: {of: last_mean, field: closed_loop.onestep_gate.changed}}
        - {name: "{Model}GateUnchangedClosed", format: rate, quantity: {of: last_mean, field: closed_loop.gate.unchanged}}
        - {name: "{Model}GateUnchangedOnestep", format: rate, quantity: {of: last_mean, field: closed_loop.onestep_gate.unchanged}}
        - {name: "{Model}GatedPusherDistanceClosed", format: value, quantity: {of: last_mean, field: closed_loop.gated_pusher_distance.closed}}
        - {name: "{Model}GatedPusherDistanceOnestep", format: value, quantity: {of: last_mean, field: closed_loop.gated_pusher_distance.onestep}}
        - {name: "{Model}StepPredictedGated", format: value, quantity: {of: last_mean, field: closed_loop.step.predicted_gated}}
        - {name: "{Model}StepPredictedGatedPNinetyNine", format: value, quantity: {of: last_mean, field: closed_loop.step.predicted_gated_p99}}
        - {name: "{Model}FedYawOutsideShare", format: percent, percent: true, quantity: {of: last_mean, field: closed_loop.fed_yaw_outside}}
    # one step: movers' translation (m) against no-op's on the evaluation split, the step ratio on the
    # held-out transitions in the hard subset and the others, and the inputs at the first step off the table
    - each: [sparse, sparse_converged, sparse_all]
      macros:
        - {name: "{Model}OnestepMoverTranslation", format: value, quantity: {of: mean, field: onestep.translation.model, kind: diagnosis}}
        - {name: "{Model}OnestepMoverYaw", format: value, quantity: {of: mean, field: onestep.yaw.model, kind: diagnosis}}
        - {name: "{Model}StepRatio", format: times, quantity: {of: mean, field: onestep.step_ratio, kind: diagnosis}}
        - {name: "{Model}StepRatioHeldoutHard", format: times, quantity: {of: mean, field: heldout_onestep.hard.step_ratio, kind: diagnosis}}
        - {name: "{Model}StepRatioHeldoutOther", format: times, quantity: {of: mean, field: heldout_onestep.other.step_ratio, kind: diagnosis}}
        - {name: "{Model}HeldoutOtherTranslation", format: value, quantity: {of: mean, field: heldout_onestep.other.translation.model, kind: diagnosis}}
        - {name: "{Model}FirstOffOutside", format: percent, percent: true, quantity: {of: mean, field: first_off.outside_any, kind: diagnosis}}
        - {name: "{Model}FirstOffOutsideX", format: percent, percent: true, quantity: {of: mean, field: first_off.outside_events.0, kind: diagnosis}}
        - {name: "{Model}FirstOffHorizon", format: steps, quantity: {of: mean, field: first_off.horizon_median, kind: diagnosis}}
    # the squared-error delta loss, part by part, on the train split's changed slots: the yaw share of the
    # target's mean square (percent), and the model's xy mean square error over the target's (1 = predicting 0)
    - {name: DeltaTargetYawShare, format: percent2, percent: true, quantity: {of: part_share, model: sparse, part: train_squares.target_yaw, rest: train_squares.target_xy}}
    - {name: DeltaTargetYawTailShare, format: percent, percent: true, quantity: {of: mean, model: sparse, field: train_squares.target_yaw_tail_share, kind: diagnosis}}
    # changed slots of boxes that tilt past evaluation.upright_tilt_deg, and their share of the yaw target
    - {name: TiltedChangedShare, format: percent, percent: true, quantity: {of: mean, model: sparse, field: train_squares.tilted_share, kind: diagnosis}}
    - {name: TiltedYawTargetShare, format: percent, percent: true, quantity: {of: mean, model: sparse, field: train_squares.target_yaw_tilted_share, kind: diagnosis}}
    - each: [sparse, sparse_converged, sparse_all]
      macros:
        - {name: "{Model}TrainXYErrorOverZero", format: times, quantity: {of: field_ratio, num: train_squares.error_xy, den: train_squares.target_xy}}
    - {name: NoopOnestepMoverTranslation, format: value, quantity: {of: mean, model: sparse, field: onestep.translation.noop, kind: diagnosis}}
    - {name: NoopOnestepMoverYaw, format: value, quantity: {of: mean, model: sparse, field: onestep.yaw.noop, kind: diagnosis}}
    - {name: NoopHeldoutOtherTranslation, format: value, quantity: {of: mean, model: sparse, field: heldout_onestep.other.translation.noop, kind: diagnosis}}
    # changed held-out slots outside the hard subset over all changed slots
    - {name: HeldoutOtherChangedShare, format: percent, percent: true, quantity: {of: part_share, model: sparse, part: heldout_onestep.other.changed_slots, rest: heldout_onestep.hard.changed_slots}}

# over every object count the count-invariant model has transfer metrics at (no N in the name)
transfer:
  - {name: TransferRetention, format: percent2, quantity: {of: retention, model: sparse_invariant}}
  - {name: TransferFoneDiagonal, format: value, quantity: {of: transfer_mean, model: sparse_invariant, diagonal: true}}
  - {name: TransferFoneOffDiagonal, format: value, quantity: {of: transfer_mean, model: sparse_invariant, diagonal: false}}

# at the planning N, per condition with records ({Model}: its stem), the fields of swm/plan/stats.py's FIELDS
# in their formats; learned: only of the conditions played per training seed (mean ± std, the weakest and
# strongest seed)
planning:
  conditions:
    - {name: "{Model}Success", format: rate, quantity: {of: mean, field: success, kind: planning}}
    - {name: "{Model}SuccessPm", format: ratepm, learned: true, quantity: {of: values, field: success, kind: planning}}
    - {name: "{Model}FinalDist", format: value, quantity: {of: mean, field: final_distance, kind: planning}}
    - {name: "{Model}FinalDistPm", format: pm, learned: true, quantity: {of: values, field: final_distance, kind: planning}}
    - {name: "{Model}Steps", format: steps, quantity: {of: mean, field: steps, kind: planning}}
    - {name: "{Model}InitialDist", format: value, quantity: {of: mean, field: initial_distance, kind: planning}}
    - {name: "{Model}SuccessSeedMin", format: rate, learned: true, quantity: {of: seed_min, field: success, kind: planning}}
    - {name: "{Model}SuccessSeedMax", format: rate, learned: true, quantity: {of: seed_max, field: success, kind: planning}}
    # of the successful episodes, mean over the seeds that have any
    - {name: "{Model}StepsSuccess", format: steps, quantity: {of: solved_mean}}
  # after the conditions: sparse's success, round 2 over round 1 and over random; round 1's final
  # distance over round 2's (the text's "halves final distance")
  compared:
    - {name: SparseContactSparseRoundOneSuccessGain, format: rate, quantity: {of: difference, a: sparse_contact, b: sparse_round1, field: success, kind: planning}}
    - {name: SparseContactRandomSuccessGain, format: rate, quantity: {of: difference, a: sparse_contact, b: random, field: success, kind: planning}}
    - {name: SparseContactSparseRoundOneFinalDistRatio, format: times, quantity: {of: ratio, num: sparse_round1, den: sparse_contact, field: final_distance, kind: planning}}
