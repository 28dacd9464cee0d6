# Tension: an Armco iron bar (2 x 2 x 12 mm, 4 x 4 x 24 particles) pulled to 50 % engineering
# strain: the two end layers at each end (grips) move apart at 5 m/s each. Johnson-Cook
# hardening (n = 0.32) puts the onset of necking (Considere) at a true strain of 0.32, so the
# bar necks before 50 %: the tensile-instability case. The whole bar starts with the
# homogeneous stretching velocity (one set per layer), so no wave leaves the grips.
# Reference: conservation of energy (the balance, summary.json mechanics.energy_balance_error).
# Mass scaling 100 (grip speed / scaled wave speed < 1 %).
# Armco iron: ../../../shared/reference/materials.md (rate term off: C = 0). SI units.
title: Tension, Armco iron bar pulled to 50 % strain
units: SI

# ---- MATERIAL ---------------------------------------------------------------------------------
materials:
  - name: armco-iron
    density: 7870                 # kg/m^3
    elastic: {youngs_modulus: 207.0e+9, poisson_ratio: 0.29}   # Pa, 1
    flow_stress: {type: johnson-cook, A: 175.0e+6, B: 380.0e+6, n: 0.32, C: 0.0,
                  m: 0.55, reference_temperature: 293.0, melt_temperature: 1811.0}   # Pa, K

# ---- DISCRETISATION ---------------------------------------------------------------------------
bodies:
  - name: bar
    material: armco-iron
    geometry: {type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 12.0e-3]}
    spacing: 0.5e-3               # m
    sets:
      - {name: bottom_grip, region: {type: box, min: [-1, -1, -1], max: [1, 1, 1.0e-3]}}
      - {name: top_grip, region: {type: box, min: [-1, -1, 11.0e-3], max: [1, 1, 1]}}
      - {name: layer0, region: {type: box, min: [-1, -1, 0], max: [1, 1, 0.0005]}}
      - {name: layer1, region: {type: box, min: [-1, -1, 0.0005], max: [1, 1, 0.001]}}
      - {name: layer2, region: {type: box, min: [-1, -1, 0.001], max: [1, 1, 0.0015]}}
      - {name: layer3, region: {type: box, min: [-1, -1, 0.0015], max: [1, 1, 0.002]}}
      - {name: layer4, region: {type: box, min: [-1, -1, 0.002], max: [1, 1, 0.0025]}}
      - {name: layer5, region: {type: box, min: [-1, -1, 0.0025], max: [1, 1, 0.003]}}
      - {name: layer6, region: {type: box, min: [-1, -1, 0.003], max: [1, 1, 0.0035]}}
      - {name: layer7, region: {type: box, min: [-1, -1, 0.0035], max: [1, 1, 0.004]}}
      - {name: layer8, region: {type: box, min: [-1, -1, 0.004], max: [1, 1, 0.0045]}}
      - {name: layer9, region: {type: box, min: [-1, -1, 0.0045], max: [1, 1, 0.005]}}
      - {name: layer10, region: {type: box, min: [-1, -1, 0.005], max: [1, 1, 0.0055]}}
      - {name: layer11, region: {type: box, min: [-1, -1, 0.0055], max: [1, 1, 0.006]}}
      - {name: layer12, region: {type: box, min: [-1, -1, 0.006], max: [1, 1, 0.0065]}}
      - {name: layer13, region: {type: box, min: [-1, -1, 0.0065], max: [1, 1, 0.007]}}
      - {name: layer14, region: {type: box, min: [-1, -1, 0.007], max: [1, 1, 0.0075]}}
      - {name: layer15, region: {type: box, min: [-1, -1, 0.0075], max: [1, 1, 0.008]}}
      - {name: layer16, region: {type: box, min: [-1, -1, 0.008], max: [1, 1, 0.0085]}}
      - {name: layer17, region: {type: box, min: [-1, -1, 0.0085], max: [1, 1, 0.009]}}
      - {name: layer18, region: {type: box, min: [-1, -1, 0.009], max: [1, 1, 0.0095]}}
      - {name: layer19, region: {type: box, min: [-1, -1, 0.0095], max: [1, 1, 0.01]}}
      - {name: layer20, region: {type: box, min: [-1, -1, 0.01], max: [1, 1, 0.0105]}}
      - {name: layer21, region: {type: box, min: [-1, -1, 0.0105], max: [1, 1, 0.011]}}
      - {name: layer22, region: {type: box, min: [-1, -1, 0.011], max: [1, 1, 0.0115]}}
      - {name: layer23, region: {type: box, min: [-1, -1, 0.0115], max: [1, 1, 0.012]}}

# ---- PHYSICS ----------------------------------------------------------------------------------
modules:
  mechanics:
    mass_scaling: 100.0
    boundary_conditions:
      - {body: bar, set: bottom_grip, velocity: [0, 0, -5.0]}   # m/s
      - {body: bar, set: top_grip, velocity: [0, 0, 5.0]}       # m/s
    initial_velocity:          # homogeneous stretching, m/s
      - {body: bar, set: layer0, velocity: [0, 0, -4.79167]}
      - {body: bar, set: layer1, velocity: [0, 0, -4.375]}
      - {body: bar, set: layer2, velocity: [0, 0, -3.95833]}
      - {body: bar, set: layer3, velocity: [0, 0, -3.54167]}
      - {body: bar, set: layer4, velocity: [0, 0, -3.125]}
      - {body: bar, set: layer5, velocity: [0, 0, -2.70833]}
      - {body: bar, set: layer6, velocity: [0, 0, -2.29167]}
      - {body: bar, set: layer7, velocity: [0, 0, -1.875]}
      - {body: bar, set: layer8, velocity: [0, 0, -1.45833]}
      - {body: bar, set: layer9, velocity: [0, 0, -1.04167]}
      - {body: bar, set: layer10, velocity: [0, 0, -0.625]}
      - {body: bar, set: layer11, velocity: [0, 0, -0.208333]}
      - {body: bar, set: layer12, velocity: [0, 0, 0.208333]}
      - {body: bar, set: layer13, velocity: [0, 0, 0.625]}
      - {body: bar, set: layer14, velocity: [0, 0, 1.04167]}
      - {body: bar, set: layer15, velocity: [0, 0, 1.45833]}
      - {body: bar, set: layer16, velocity: [0, 0, 1.875]}
      - {body: bar, set: layer17, velocity: [0, 0, 2.29167]}
      - {body: bar, set: layer18, velocity: [0, 0, 2.70833]}
      - {body: bar, set: layer19, velocity: [0, 0, 3.125]}
      - {body: bar, set: layer20, velocity: [0, 0, 3.54167]}
      - {body: bar, set: layer21, velocity: [0, 0, 3.95833]}
      - {body: bar, set: layer22, velocity: [0, 0, 4.375]}
      - {body: bar, set: layer23, velocity: [0, 0, 4.79167]}

# ---- TIME INTEGRATION: 6 mm elongation at 10 m/s ----------------------------------------------
time:
  end: 6.0e-4                     # s

# ---- OUTPUT -----------------------------------------------------------------------------------
output: {frames: false, checkpoint: false}
