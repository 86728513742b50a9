# The study of "Modeling What Changes" (the README cites it), every value in one
# place. Section marks (#environment and the like) point to docs/definitions.md. Validated against
# workflow/schemas/config.schema.yaml before any job runs.

objects: [3, 5, 8]          # box counts N (#environment)
seeds: [0, 1, 2]            # one seed drives data, split and initialisation (#training)

env:                        # #environment: MuJoCo tabletop
  timestep: 0.005
  integrator: implicitfast
  gravity: -9.81
  substeps: 10              # physics steps per action (control period substeps · timestep)
  geom: {condim: 4, friction: [0.8, 0.05, 0.01], solref: [0.01, 1]}
  joint: {damping: 1.0, armature: 0.01}   # defaults; boxes use <freejoint/>, which ignores them
  actuator_kp: 300
  table:
    half_size: [&table_half 0.34, 0.34, 0.04]   # the deadband sweep ends at table_half
    z: 0.04
    wall_half_thickness: 0.01
    wall_half_height: 0.05
  box: {half_size: 0.025, mass: 0.08, friction: [0.12, 0.01, 0.002], z: 0.105}
  pusher:
    radius: 0.02
    mass: 0.2
    friction: [0.2, 0.02, 0.01]
    z: 0.105
    range: 0.26             # slide-joint range and actuator ctrlrange, ±
    start: [0.0, -0.22]
  action_scale: 0.04        # target = pusher + action_scale·clip(a)
  goal: [0.18, 0.18]
  goal_z: 0.081
  success_radius: 0.05      # box 0 within this distance of the goal (m)
  layout:
    max_tries: 2000         # rejection-sampling budget per box
    clearance: 0.1          # from the pusher start and from the goal
    by_count:               # bound b (xy uniform in [-b, b]²) and separation per N
      - {n: 3, bound: 0.18, separation: 0.12}
      - {n: 5, bound: 0.18, separation: 0.12}
      - {n: 8, bound: 0.22, separation: 0.09}

policies:                   # #policies
  scripted: {behind: 0.08, switch: 0.028, lead: 0.015, gain: 6.0}

labels:                     # #labels
  eps_xy: 1.0e-3            # changed: |Δxy| > eps_xy or |Δyaw| > eps_yaw
  eps_yaw: 1.0e-2
  hard_min_xy: 0.02         # hard subset: max_i |Δxy_i| >= hard_min_xy and some object changed

data:                       # #data
  prediction: {episodes: 250, max_steps: 100, subset: hard}   # scripted, per (N, seed); models train on the hard subset
  heldout: {episodes: 250, max_steps: 100, seed: 100}  # scripted, per N; seed unused by training
  planning:                 # N = 3, both streams in one data set
    n: 3
    scripted: {episodes: 200, max_steps: 80, seed: 200}
    random: {episodes: 350, max_steps: 60, seed: 201}
    split_seed: 0
    subset: all             # no hard filter: the planning models train on every transition

split:                      # #splits
  fractions: [0.8, 0.1, 0.1]   # train / val / test, by episode, before the hard filter
  fingerprint_decimals: 4      # initial box poses rounded to this many decimals before hashing

models:                     # #models architectures, #training epochs; `match` sizes a model to another's parameters;
                            # `style`: its label in tables (LaTeX), its colour and plain text in figures
  noop: {kind: noop, style: {label: 'no-op', colour: '#7f7f7f'}}
  dense: {kind: dense, hidden: 256, residual: false, epochs: 25, style: {label: dense, colour: '#d62728'}}
  dense_matched: {kind: dense, match: sparse, residual: false, epochs: 25, style: {label: dense-matched, colour: '#ff7f0e'}}
  dense_residual: {kind: dense, hidden: 256, residual: true, epochs: 25, style: {label: dense-residual, colour: '#9467bd'}}   # the rung the paper names as missing
  oc_abs: {kind: oc, match: sparse, residual: false, epochs: 15, style: {label: '\textsc{oc-abs}', colour: '#8c564b', text: oc-abs}}
  oc_res: {kind: oc, match: sparse, residual: true, epochs: 15, style: {label: '\textsc{oc-res}', colour: '#e377c2', text: oc-res}}
  sparse: {kind: sparse, mode: global, hidden: 128, temperature: 1.0, lambda_s: 0.2, epochs: 15, style: {label: sparse, colour: '#1f77b4'}}
  sparse_invariant: {kind: sparse, mode: invariant, hidden: 128, temperature: 1.0, epochs: 15, lambda_s: 0.2, style: {label: 'sparse (invariant)', colour: '#17becf'}}  # #metrics transfer
  # not the paper's: variants of sparse that test a cause of the rollout's deviation (docs/authors-definitions.md), trained only
  # where evaluation.diagnosis asks for them (N=3): to convergence, and on every transition (not the hard subset)
  sparse_converged: {kind: sparse, mode: global, hidden: 128, temperature: 1.0, lambda_s: 0.2, epochs: 300, style: {label: 'sparse (converged)', colour: '#2ca02c'}}
  sparse_all: {kind: sparse, mode: global, hidden: 128, temperature: 1.0, lambda_s: 0.2, epochs: 100, subset: all, style: {label: 'sparse (every transition)', colour: '#bcbd22'}}

tables:                     # the models of the tables that list models, in their columns' or rows' order
  ladder: [dense, dense_residual, oc_abs, oc_res, sparse, noop]   # the capacity-matched ladder's rungs
  rollout: [sparse, dense, noop, dense_residual, oc_res]          # open-loop rollout, and the world-model figure
  transfer: [sparse_invariant, dense]                             # cross-count transfer, and the world-model figure

training:                   # #training: Adam, shuffled in-memory batches, best-validation checkpoint
  lr: 1.0e-3
  batch_size: 128
  threads: 1

ablation:                   # #metrics sparsity sweep: the `model` retrained with each lambda_s
  model: sparse
  objects: [3]
  lambda_s: [0.0, 0.05, 0.2, 0.5, 1.0]

sample_efficiency:          # #metrics: each model retrained on a seeded random share of its train episodes
  models: [sparse, dense]
  fractions: [0.1, 0.25, 0.5]   # nested; the 100% point is the model itself

planning:                   # #planning: N = data.planning.n, box 0 to the goal
  models:                   # trained on data/planning, one per training seed (config `seeds`)
    sparse_contact: {kind: sparse, mode: contact, hidden: 128, temperature: 1.0, lambda_s: 0.05, epochs: 25}
    dense_planning: {kind: dense, hidden: 256, residual: false, epochs: 25}
  conditions:               # what chooses the actions: each names its type (swm/plan: oracle, policy, model)
    oracle: {type: oracle}                          # CEM on the true simulator
    scripted: {type: policy, policy: scripted}      # the data-collection controller (#policies)
    random: {type: policy, policy: random}
    sparse_contact: {type: model, model: sparse_contact, data: planning}   # CEM on a checkpoint
    dense_planning: {type: model, model: dense_planning, data: planning}
    sparse_round1: {type: model, model: sparse, data: N3}                  # prediction-trained ("round 1")
    dense_round1: {type: model, model: dense, data: N3}
  beside:                   # conditions beside Table IV's, in no table: the released code's layouts
    random_authors: {type: policy, policy: random, streams: authors}       # 1000 + i and action streams
    scripted_authors: {type: policy, policy: scripted, streams: authors}   # (swm.plan.authors)
    sparse_contact_authors: {type: model, model: sparse_contact, data: planning, streams: authors}
    sparse_contact_warm_best: {type: model, model: sparse_contact, data: planning, warm_start: best}  # their CEM warm start
  episodes: 20              # per condition and training seed ...
  layout_seed: 1000         # ... on layouts layout_seed + i
  # a job plays this many of a condition's episodes, by its type: the oracle's, physics-bound,
  # over several jobs; a learned condition's side by side in one (in lockstep, an episode's step
  # costs less the more episodes share it: benchmarks/plan.py)
  episodes_per_job: {oracle: 5, model: 20, policy: 20}
  max_steps: 60
  cem: {horizon: 15, samples: 256, iterations: 3, elite_fraction: 0.1, init_std: 0.6, min_std: 0.05}
  cost: {terminal: 3.0, proximity: 0.3}   # mean_h d_h + terminal·d_H + proximity·mean_h |pusher_h - box0_h|
  # MuJoCo rollout threads of the oracle (each candidate is independent: same result). One: the
  # CEM between rollouts is serial, so a slice on two threads keeps its second core mostly idle
  # (mean_load in logs/benchmark/plan/), and two one-thread jobs side by side do nearly twice the work.
  oracle_threads: 1

evaluation:                 # #metrics
  split: test               # evaluations use this split ...
  subset: hard              # ... and these of its transitions (hard: the hard subset of #labels)
  # A box tilted more than this at either end of a step is not upright: its ZYX yaw is not its
  # heading there (docs/definitions.md#metrics). One-step error is also scored on upright slots only.
  upright_tilt_deg: 10
  latency: {warmup: 50, calls: 500, threads: 1}
  rollout: {horizon: 20}    # from every step of every held-out episode, all its transitions
  # Dense's deadband sweep (paper App. B). The paper swept tau over paper_range (shaded on the
  # figure), where our dense precision is flat: dense regresses absolute poses, so even on
  # unchanged objects its predicted |Δxy| is mostly above those taus, and its precision moves
  # only at taus of centimetres and more (figures/deadband.pdf; per tau: results/metrics/deadband/).
  # So the sweep runs to the table's half-size, log-spaced: per_decade taus a decade from tau_min
  # (tau_min times each power of ten on the grid), then tau_max itself.
  deadband: {models: [dense], tau_min: 1.0e-3, tau_max: *table_half, per_decade: 10, paper_range: [1.0e-3, 1.0e-2]}
  qualitative: {n: 3, seed: 0, scenes: 2, models: [sparse, dense]}
  diagnosis: {variants: [sparse_converged, sparse_all], objects: [3]}   # tables/rollout_diagnosis.tex: sparse, and these at these N

claims:                     # the claims ledger, workflow/reference/claims.yaml (tables/claims.tex)
  # a cause whose `requires` no longer holds: fail (the claims job stops, naming the claim) or
  # withhold (the cause is replaced by what it requires; the smoke DAG, whose few episodes
  # decide nothing)
  unmet_requirement: fail
