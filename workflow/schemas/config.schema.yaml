$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  The study's configuration (config.yaml). Every object is closed
  (additionalProperties false), so a misspelt key fails validation by name.
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  count: {type: integer, minimum: 1}
  seed: {type: integer, minimum: 0}
  friction:
    type: array
    items: {type: number, minimum: 0}
    minItems: 3
    maxItems: 3
  xy:
    type: array
    items: {type: number}
    minItems: 2
    maxItems: 2
  model:
    type: object
    additionalProperties: false
    required: [kind]
    properties:
      kind: {enum: [noop, dense, oc, sparse]}
      hidden: {type: integer, minimum: 1}
      match: {type: string}
      residual: {type: boolean}
      mode: {enum: [global, invariant, contact]}
      temperature: {$ref: "#/$defs/positive"}
      lambda_s: {type: number, minimum: 0}
      epochs: {$ref: "#/$defs/count"}
  stream:
    type: object
    additionalProperties: false
    required: [episodes, max_steps, seed]
    properties:
      episodes: {$ref: "#/$defs/count"}
      max_steps: {$ref: "#/$defs/count"}
      seed: {$ref: "#/$defs/seed"}
  subset: {enum: [all, hard]}

type: object
additionalProperties: false
required: [objects, seeds, env, policies, labels, data, split, models, training, ablation, sample_efficiency, planning,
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
    type: object
    additionalProperties: false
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
      layout:
        type: object
        additionalProperties: false
        required: [max_tries, clearance, by_count]
        properties:
          max_tries: {$ref: "#/$defs/count"}
          clearance: {type: number, minimum: 0}
          by_count:
            type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [n, bound, separation]
              properties:
                n: {$ref: "#/$defs/count"}
                bound: {$ref: "#/$defs/positive"}
                separation: {type: number, minimum: 0}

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
        additionalProperties: {$ref: "#/$defs/model"}
        propertyNames: {pattern: "^[a-z][a-z_]*$"}
      conditions:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
        additionalProperties:
          oneOf:
            - {type: object, additionalProperties: false, required: [planner], properties: {planner: {const: oracle}}}
            - {type: object, additionalProperties: false, required: [policy],
               properties: {policy: {enum: [scripted, random]}}}
            - {type: object, additionalProperties: false, required: [model, data],
               properties: {model: {type: string}, data: {type: string, pattern: "^(N[0-9]+|planning)$"}}}
      episodes: {$ref: "#/$defs/count"}
      layout_seed: {$ref: "#/$defs/seed"}
      episodes_per_job: {$ref: "#/$defs/count"}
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

  evaluation:
    type: object
    additionalProperties: false
    required: [split, subset, latency, rollout, deadband, qualitative]
    properties:
      split: {enum: [train, val, test]}
      subset: {enum: [hard, all]}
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
        required: [models, tau_min, tau_max, points]
        properties:
          models: {type: array, items: {type: string}}
          tau_min: {$ref: "#/$defs/positive"}
          tau_max: {$ref: "#/$defs/positive"}
          points: {type: integer, minimum: 2}
      qualitative:
        type: object
        additionalProperties: false
        required: [n, seed, scenes, models]
        properties:
          n: {$ref: "#/$defs/count"}
          seed: {$ref: "#/$defs/seed"}
          scenes: {$ref: "#/$defs/count"}
          models: {type: array, items: {type: string}, minItems: 1}
