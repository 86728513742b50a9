$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  The study's configuration (config.yaml). Every object is closed
  (additionalProperties or unevaluatedProperties false), so a misspelt key fails
  validation by name. `$defs/slices` describes what each verb's --config holds.
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  count: {type: integer, minimum: 1}
  seed: {type: integer, minimum: 0}
  warm_start: {enum: [mean, best]}  # CEM's next mean: the refitted mean shifted (ours) or the best sequence (theirs)
  streams: {enum: [ours, authors]}  # a planning condition's layout and action streams: ours, or the released code's
  # A planning condition (planning.conditions, planning.beside): its `type`, one of the types
  # swm/plan's modules declare (CONDITION_TYPE), and the keys that type takes. swm.config puts
  # the schema derived from those declarations here (swm.plan.condition_schema) before it checks.
  condition: {type: object, required: [type]}
  episodes_per_job: {type: object}  # per condition type (filled in by swm.config from swm.plan)
  friction:
    type: array
    items: {type: number, minimum: 0}
    minItems: 3
    maxItems: 3
  span:  # [low, high]
    type: array
    items: {$ref: "#/$defs/positive"}
    minItems: 2
    maxItems: 2
  xy:
    type: array
    items: {type: number}
    minItems: 2
    maxItems: 2
  # An entry of `models:`; `model_fields` leaves it open so that a training job's entry
  # (with the `fraction` of the sample-efficiency series) can add to it. The kinds and what
  # each takes are the model families' (the FAMILY of each module of swm/models/):
  # swm.config.schema() fills in kind's enum, a property for every option some family
  # takes, and one rule per kind in allOf (`message` is what swm prints).
  model_fields:
    type: object
    required: [kind]
    properties:
      kind: {enum: []}  # the declared kinds
      subset: {$ref: "#/$defs/subset"}  # the transitions it trains on, if not its data set's
      style: {$ref: "#/$defs/style"}
    allOf: []  # per kind: its options' rules, and no option only other kinds take
  # how tables and figures show a model (one without: its name, a colour picked by its name)
  style:
    type: object
    required: [label, colour]
    additionalProperties: false
    properties:
      label: {type: string}  # LaTeX, as a table head prints it
      colour: {type: string, pattern: "^#[0-9a-f]{6}$"}  # in figures
      text: {type: string}  # plain text for figures, where the label has LaTeX markup
  styles: {type: object, additionalProperties: {$ref: "#/$defs/style"}}  # of the models an output reads
  feature_mode: {enum: []}  # swm.models.features.MODES
  model_list: {type: array, items: {type: string}, minItems: 1, uniqueItems: true}
  model:
    $ref: "#/$defs/model_fields"
    unevaluatedProperties: false
  stream_fields:
    type: object
    required: [episodes, max_steps]
    properties:
      episodes: {$ref: "#/$defs/count"}
      max_steps: {$ref: "#/$defs/count"}
      seed: {$ref: "#/$defs/seed"}
  stream:
    $ref: "#/$defs/stream_fields"
    required: [seed]
    unevaluatedProperties: false
  # of a split: every transition, or the hard subset (docs/definitions.md#labels); a split's files. Their enums
  # are the code's (swm/data/names.py), which swm.config.schema() adds.
  subset: {type: string}
  split: {type: string}
  # env and its layout without the layout's per-count entries: the config's env adds
  # `by_count`, a generation job's env has the one entry of its count resolved.
  env_fields:
    type: object
    required: [timestep, integrator, gravity, substeps, geom, joint, actuator_kp, table, box,
               pusher, action_scale, goal, goal_z, success_radius, layout]
    properties:
      timestep: {$ref: "#/$defs/positive"}
      integrator: {enum: [Euler, RK4, implicit, implicitfast]}
      gravity: {type: number}
      substeps: {$ref: "#/$defs/count"}
      geom:
        type: object
        additionalProperties: false
        required: [condim, friction, solref]
        properties:
          condim: {enum: [1, 3, 4, 6]}
          friction: {$ref: "#/$defs/friction"}
          solref: {$ref: "#/$defs/xy"}
      joint:
        type: object
        additionalProperties: false
        required: [damping, armature]
        properties:
          damping: {type: number, minimum: 0}
          armature: {type: number, minimum: 0}
      actuator_kp: {$ref: "#/$defs/positive"}
      table:
        type: object
        additionalProperties: false
        required: [half_size, z, wall_half_thickness, wall_half_height]
        properties:
          half_size:
            type: array
            items: {$ref: "#/$defs/positive"}
            minItems: 3
            maxItems: 3
          z: {type: number}
          wall_half_thickness: {$ref: "#/$defs/positive"}
          wall_half_height: {$ref: "#/$defs/positive"}
      box:
        type: object
        additionalProperties: false
        required: [half_size, mass, friction, z]
        properties:
          half_size: {$ref: "#/$defs/positive"}
          mass: {$ref: "#/$defs/positive"}
          friction: {$ref: "#/$defs/friction"}
          z: {type: number}
      pusher:
        type: object
        additionalProperties: false
        required: [radius, mass, friction, z, range, start]
        properties:
          radius: {$ref: "#/$defs/positive"}
          mass: {$ref: "#/$defs/positive"}
          friction: {$ref: "#/$defs/friction"}
          z: {type: number}
          range: {$ref: "#/$defs/positive"}
          start: {$ref: "#/$defs/xy"}
      action_scale: {$ref: "#/$defs/positive"}
      goal: {$ref: "#/$defs/xy"}
      goal_z: {type: number}
      success_radius: {$ref: "#/$defs/positive"}
  layout_fields:
    type: object
    required: [max_tries, clearance]
    properties:
      max_tries: {$ref: "#/$defs/count"}
      clearance: {type: number, minimum: 0}
  layout_entry:
    type: object
    additionalProperties: false
    required: [n, bound, separation]
    properties:
      n: {$ref: "#/$defs/count"}
      bound: {$ref: "#/$defs/positive"}
      separation: {type: number, minimum: 0}

  # What each verb's --config holds: the slice of this config its rule passes, described by
  # the parts of this schema it comes from. `python -m swm VERB` checks its --config against
  # `slices.VERB` before it reads anything else. The metric kinds' slices are not listed here:
  # swm.config.schema() adds them from what each kind declares (swm.eval.kinds).
  fraction_names:  # sample-efficiency model name -> [base model, share of train episodes]
    type: object
    additionalProperties:
      type: array
      prefixItems: [{type: string}, {$ref: "#/properties/sample_efficiency/properties/fractions/items"}]
      minItems: 2
      maxItems: 2
  ablation_names:  # sparsity-sweep model name -> its lambda_s (swm.config.ablation_names)
    type: object
    additionalProperties: {$ref: "#/properties/ablation/properties/lambda_s/items"}
  slices:
    generate:
      type: object
      additionalProperties: false
      required: [env, policies, labels, fingerprint_decimals, streams]
      properties:
        env:
          $ref: "#/$defs/env_fields"
          unevaluatedProperties: false
          properties:
            layout:
              $ref: "#/$defs/layout_fields"
              required: [bound, separation]
              unevaluatedProperties: false
              properties:
                bound: {$ref: "#/$defs/layout_entry/properties/bound"}
                separation: {$ref: "#/$defs/layout_entry/properties/separation"}
        policies: {$ref: "#/properties/policies"}
        labels: {$ref: "#/properties/labels"}
        fingerprint_decimals: {$ref: "#/properties/split/properties/fingerprint_decimals"}
        streams:
          type: array
          minItems: 1
          items:
            $ref: "#/$defs/stream_fields"
            required: [policy, seed]
            unevaluatedProperties: false
            properties:
              policy: {enum: [scripted, random]}
    split:
      type: object
      additionalProperties: false
      required: [fractions]
      properties:
        fractions: {$ref: "#/properties/split/properties/fractions"}
    train:
      type: object
      additionalProperties: false
      required: [model, match, training, subset, labels]
      properties:
        model:
          $ref: "#/$defs/model_fields"
          unevaluatedProperties: false
          properties:
            fraction: {$ref: "#/properties/sample_efficiency/properties/fractions/items"}
        match:  # the architecture of the model it is sized against, or null
          type: [object, "null"]
          required: [kind]
          properties:
            kind: {$ref: "#/$defs/model_fields/properties/kind"}
        training:
          $ref: "#/properties/training"
          required: [threads]
        subset: {$ref: "#/$defs/subset"}
        labels: {$ref: "#/properties/labels"}
        geometry:
          type: object
          additionalProperties: false
          required: [step, limit, contact_offset]
          properties:
            step: {$ref: "#/$defs/positive"}
            limit: {$ref: "#/$defs/positive"}
            contact_offset: {$ref: "#/$defs/positive"}
      if: {properties: {model: {required: [mode], properties: {mode: {const: contact}}}}}
      then: {required: [geometry]}
    table:  # the settings tables.CONFIG names (the success radius, the ablation table's sweep, a listing table's models)
      type: object
      additionalProperties: false
      properties:
        success_radius: {$ref: "#/$defs/env_fields/properties/success_radius"}
        models: {$ref: "#/$defs/model_list"}
        sweep: {$ref: "#/$defs/ablation_names"}  # the ablation table's models
        variants: {$ref: "#/properties/evaluation/properties/diagnosis/properties/variants"}
        styles: {$ref: "#/$defs/styles"}
    figure:  # the settings figures.CONFIG names for each figure
      type: object
      additionalProperties: false
      properties:
        box_half_size: {$ref: "#/$defs/env_fields/properties/box/properties/half_size"}
        table_half: {$ref: "#/$defs/positive"}
        fractions: {$ref: "#/$defs/fraction_names"}
        paper_range: {$ref: "#/$defs/span"}  # the deadband figure marks the paper's tau span
        rollout: {$ref: "#/properties/tables/properties/rollout"}  # the world-model figure's models
        transfer: {$ref: "#/properties/tables/properties/transfer"}
        eps_xy: {$ref: "#/properties/labels/properties/eps_xy"}  # the qualitative figure marks changes
        eps_yaw: {$ref: "#/properties/labels/properties/eps_yaw"}
        variants: {$ref: "#/properties/evaluation/properties/diagnosis/properties/variants"}
        styles: {$ref: "#/$defs/styles"}
    numbers:  # without objects: every N present; without fractions or ablation: no macros of that sweep
      type: object
      additionalProperties: false
      properties:
        objects: {$ref: "#/properties/objects"}
        fractions: {$ref: "#/$defs/fraction_names"}
        ablation: {$ref: "#/$defs/ablation_names"}
    compare:  # objects, fractions, ablation: numbers.tex's slice, for rows that name its macros
      type: object
      additionalProperties: false
      required: [seeds]
      properties:
        seeds: {$ref: "#/properties/seeds"}
        objects: {$ref: "#/properties/objects"}
        fractions: {$ref: "#/$defs/fraction_names"}
        ablation: {$ref: "#/$defs/ablation_names"}
    claims:  # the seeds and objects a claim is checked over; fractions, ablation: the two sweeps
      type: object
      additionalProperties: false
      required: [seeds]
      properties:
        seeds: {$ref: "#/properties/seeds"}
        objects: {$ref: "#/properties/objects"}
        fractions: {$ref: "#/$defs/fraction_names"}
        ablation: {$ref: "#/$defs/ablation_names"}
        unmet_requirement: {$ref: "#/properties/claims/properties/unmet_requirement"}
        timed: {const: true}  # the claims of wall time alone (rule claims_timed)
    plan:
      type: object
      additionalProperties: false
      required: [n, env, condition, planning]
      properties:
        n: {$ref: "#/$defs/count"}
        env: {$ref: "#/$defs/slices/generate/properties/env"}
        condition: {$ref: "#/$defs/condition"}
        policies: {$ref: "#/properties/policies"}
        planning:
          type: object
          additionalProperties: false
          required: [max_steps, layout_seed]
          properties:
            max_steps: {$ref: "#/properties/planning/properties/max_steps"}
            layout_seed: {$ref: "#/properties/planning/properties/layout_seed"}
            cem: {$ref: "#/properties/planning/properties/cem"}
            cost: {$ref: "#/properties/planning/properties/cost"}
            oracle_threads: {$ref: "#/properties/planning/properties/oracle_threads"}
    planstats:
      type: object
      additionalProperties: false
      required: [condition, threads]
      properties:
        condition: {$ref: "#/$defs/condition"}
        threads: {$ref: "#/$defs/count"}
    forest:  # none: it plots results/claims.json as it is
      type: object
      additionalProperties: false
    heatmap:  # none: it draws results/robustness.json as it is
      type: object
      additionalProperties: false
    robustness:  # nothing: the claims file and the reference builds say everything it needs
      type: object
      additionalProperties: false
    reproduction:  # the whole study config: the front page states its hash, seeds and object counts
      type: object
      additionalProperties: false
      required: [study]
      properties:
        study: {$ref: "#"}

type: object
additionalProperties: false
required: [objects, seeds, env, policies, labels, data, split, models, tables, training, ablation, sample_efficiency, planning,
  evaluation]
properties:
  objects:
    type: array
    items: {type: integer, minimum: 1, maximum: 12}
    minItems: 1
    uniqueItems: true
  seeds:
    type: array
    items: {$ref: "#/$defs/seed"}
    minItems: 1
    uniqueItems: true

  env:
    $ref: "#/$defs/env_fields"
    unevaluatedProperties: false
    properties:
      layout:
        $ref: "#/$defs/layout_fields"
        required: [by_count]
        unevaluatedProperties: false
        properties:
          by_count:
            type: array
            minItems: 1
            items: {$ref: "#/$defs/layout_entry"}

  policies:
    type: object
    additionalProperties: false
    required: [scripted]
    properties:
      scripted:
        type: object
        additionalProperties: false
        required: [behind, switch, lead, gain]
        properties:
          behind: {$ref: "#/$defs/positive"}
          switch: {$ref: "#/$defs/positive"}
          lead: {type: number}
          gain: {$ref: "#/$defs/positive"}

  labels:
    type: object
    additionalProperties: false
    required: [eps_xy, eps_yaw, hard_min_xy]
    properties:
      eps_xy: {$ref: "#/$defs/positive"}
      eps_yaw: {$ref: "#/$defs/positive"}
      hard_min_xy: {type: number, minimum: 0}

  data:
    type: object
    additionalProperties: false
    required: [prediction, heldout, planning]
    properties:
      prediction:
        type: object
        additionalProperties: false
        required: [episodes, max_steps, subset]
        properties:
          episodes: {type: integer, minimum: 3}
          max_steps: {$ref: "#/$defs/count"}
          subset: {$ref: "#/$defs/subset"}
      heldout: {$ref: "#/$defs/stream"}
      planning:
        type: object
        additionalProperties: false
        required: [n, scripted, random, split_seed, subset]
        properties:
          n: {$ref: "#/$defs/count"}
          scripted: {$ref: "#/$defs/stream"}
          random: {$ref: "#/$defs/stream"}
          split_seed: {$ref: "#/$defs/seed"}
          subset: {$ref: "#/$defs/subset"}

  split:
    type: object
    additionalProperties: false
    required: [fractions, fingerprint_decimals]
    properties:
      fractions:
        type: array
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        minItems: 3
        maxItems: 3
      fingerprint_decimals: {type: integer, minimum: 0, maximum: 12}

  models:
    type: object
    required: [noop, dense, dense_matched, dense_residual, oc_abs, oc_res, sparse]
    propertyNames: {pattern: "^[a-z][a-z_]*$"}
    additionalProperties: {$ref: "#/$defs/model"}

  tables:  # the models each table that lists models shows, in order (names of `models`)
    type: object
    additionalProperties: {$ref: "#/$defs/model_list"}  # a table added in its module (swm.render.outputs)
    required: [ladder, rollout, transfer]
    properties:
      ladder: {$ref: "#/$defs/model_list"}
      rollout: {$ref: "#/$defs/model_list"}
      transfer: {$ref: "#/$defs/model_list"}

  training:
    type: object
    additionalProperties: false
    required: [lr, batch_size]
    properties:
      lr: {$ref: "#/$defs/positive"}
      batch_size: {$ref: "#/$defs/count"}
      threads: {type: integer, minimum: 1, default: 1}

  ablation:
    type: object
    additionalProperties: false
    required: [model, objects, lambda_s]
    properties:
      model: {type: string}
      objects:
        type: array
        items: {$ref: "#/$defs/count"}
      lambda_s:
        type: array
        items: {type: number, minimum: 0}
        minItems: 1

  sample_efficiency:
    type: object
    additionalProperties: false
    required: [models, fractions]
    properties:
      models: {type: array, items: {type: string}}
      fractions:
        type: array
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}

  planning:
    type: object
    additionalProperties: false
    required: [models, conditions, episodes, layout_seed, episodes_per_job, max_steps, cem, cost, oracle_threads]
    properties:
      models:
        type: object
        propertyNames: {pattern: "^[a-z][a-z_]*$"}
        additionalProperties: {$ref: "#/$defs/model"}
      conditions:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
        additionalProperties: {$ref: "#/$defs/condition"}
      beside:  # more conditions, played like the others but shown in no table
        type: object
        propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
        additionalProperties: {$ref: "#/$defs/condition"}
      episodes: {$ref: "#/$defs/count"}
      layout_seed: {$ref: "#/$defs/seed"}
      episodes_per_job: {$ref: "#/$defs/episodes_per_job"}
      max_steps: {$ref: "#/$defs/count"}
      cem:
        type: object
        additionalProperties: false
        required: [horizon, samples, iterations, elite_fraction, init_std, min_std]
        properties:
          horizon: {$ref: "#/$defs/count"}
          samples: {type: integer, minimum: 2}
          iterations: {$ref: "#/$defs/count"}
          elite_fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
          init_std: {$ref: "#/$defs/positive"}
          min_std: {type: number, minimum: 0}
      cost:
        type: object
        additionalProperties: false
        required: [terminal, proximity]
        properties:
          terminal: {type: number, minimum: 0}
          proximity: {type: number, minimum: 0}
      oracle_threads: {$ref: "#/$defs/count"}

  claims:
    type: object
    additionalProperties: false
    default: {}
    properties:
      unmet_requirement: {enum: [fail, withhold], default: fail}

  evaluation:
    type: object
    additionalProperties: false
    required: [split, subset, latency, rollout, deadband, qualitative, diagnosis, upright_tilt_deg]
    properties:
      upright_tilt_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
      diagnosis:
        type: object
        additionalProperties: false
        required: [variants, objects]
        properties:
          variants: {type: array, items: {type: string}}
          objects: {type: array, items: {$ref: "#/$defs/count"}, minItems: 1}
      split: {$ref: "#/$defs/split"}
      subset: {$ref: "#/$defs/subset"}
      latency:
        type: object
        additionalProperties: false
        properties:
          warmup: {type: integer, minimum: 0, default: 50}
          calls: {type: integer, minimum: 1, default: 500}
          threads: {type: integer, minimum: 1, default: 1}
      rollout:
        type: object
        additionalProperties: false
        required: [horizon]
        properties:
          horizon: {$ref: "#/$defs/count"}
      deadband:
        type: object
        additionalProperties: false
        required: [models, tau_min, tau_max, per_decade, paper_range]
        properties:
          models: {type: array, items: {type: string}}
          # log-spaced taus: per_decade a decade from tau_min, then tau_max (above tau_min,
          # the verb checks); dense's precision is flat over the paper's paper_range, so the
          # sweep runs on to the table's half-size (config.yaml says why)
          tau_min: {$ref: "#/$defs/positive"}
          tau_max: {$ref: "#/$defs/positive"}
          per_decade: {type: integer, minimum: 1}
          paper_range: {$ref: "#/$defs/span"}  # the paper's swept span (m), marked on the figure
      qualitative:
        type: object
        additionalProperties: false
        required: [n, seed, scenes, models]
        properties:
          n: {$ref: "#/$defs/count"}
          seed: {$ref: "#/$defs/seed"}
          scenes: {$ref: "#/$defs/count"}
          models: {type: array, items: {type: string}, minItems: 1}
