# Tension: an Armco iron plate 20 x 10 x 1 mm with a central hole of radius 2.5 mm (particles
# from make_plate_with_hole.py, spacing 0.5 mm, two particles thick), pulled along x to 20 %
# engineering strain: the two end layers at each end move apart at 5 m/s each. The hole
# concentrates the strain (elastic factor 3, Kirsch) and the ligaments neck.
# The whole plate starts with the homogeneous stretching velocity (one set per layer).
# Reference: conservation of energy (summary.json mechanics.energy_balance_error).
# Mass scaling 100. Armco iron: ../../../shared/reference/materials.md (C = 0). SI units.
title: Tension, Armco iron plate with a hole pulled to 20 % strain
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
  - name: plate
    material: armco-iron
    geometry: {type: file, path: plate_with_hole.csv}
    spacing: 0.5e-3               # m
    sets:
      - {name: left_grip, region: {type: box, min: [-1, -1, -1], max: [1.0e-3, 1, 1]}}
      - {name: right_grip, region: {type: box, min: [19.0e-3, -1, -1], max: [1, 1, 1]}}
      - {name: layer0, region: {type: box, min: [0, -1, -1], max: [0.0005, 1, 1]}}
      - {name: layer1, region: {type: box, min: [0.0005, -1, -1], max: [0.001, 1, 1]}}
      - {name: layer2, region: {type: box, min: [0.001, -1, -1], max: [0.0015, 1, 1]}}
      - {name: layer3, region: {type: box, min: [0.0015, -1, -1], max: [0.002, 1, 1]}}
      - {name: layer4, region: {type: box, min: [0.002, -1, -1], max: [0.0025, 1, 1]}}
      - {name: layer5, region: {type: box, min: [0.0025, -1, -1], max: [0.003, 1, 1]}}
      - {name: layer6, region: {type: box, min: [0.003, -1, -1], max: [0.0035, 1, 1]}}
      - {name: layer7, region: {type: box, min: [0.0035, -1, -1], max: [0.004, 1, 1]}}
      - {name: layer8, region: {type: box, min: [0.004, -1, -1], max: [0.0045, 1, 1]}}
      - {name: layer9, region: {type: box, min: [0.0045, -1, -1], max: [0.005, 1, 1]}}
      - {name: layer10, region: {type: box, min: [0.005, -1, -1], max: [0.0055, 1, 1]}}
      - {name: layer11, region: {type: box, min: [0.0055, -1, -1], max: [0.006, 1, 1]}}
      - {name: layer12, region: {type: box, min: [0.006, -1, -1], max: [0.0065, 1, 1]}}
      - {name: layer13, region: {type: box, min: [0.0065, -1, -1], max: [0.007, 1, 1]}}
      - {name: layer14, region: {type: box, min: [0.007, -1, -1], max: [0.0075, 1, 1]}}
      - {name: layer15, region: {type: box, min: [0.0075, -1, -1], max: [0.008, 1, 1]}}
      - {name: layer16, region: {type: box, min: [0.008, -1, -1], max: [0.0085, 1, 1]}}
      - {name: layer17, region: {type: box, min: [0.0085, -1, -1], max: [0.009, 1, 1]}}
      - {name: layer18, region: {type: box, min: [0.009, -1, -1], max: [0.0095, 1, 1]}}
      - {name: layer19, region: {type: box, min: [0.0095, -1, -1], max: [0.01, 1, 1]}}
      - {name: layer20, region: {type: box, min: [0.01, -1, -1], max: [0.0105, 1, 1]}}
      - {name: layer21, region: {type: box, min: [0.0105, -1, -1], max: [0.011, 1, 1]}}
      - {name: layer22, region: {type: box, min: [0.011, -1, -1], max: [0.0115, 1, 1]}}
      - {name: layer23, region: {type: box, min: [0.0115, -1, -1], max: [0.012, 1, 1]}}
      - {name: layer24, region: {type: box, min: [0.012, -1, -1], max: [0.0125, 1, 1]}}
      - {name: layer25, region: {type: box, min: [0.0125, -1, -1], max: [0.013, 1, 1]}}
      - {name: layer26, region: {type: box, min: [0.013, -1, -1], max: [0.0135, 1, 1]}}
      - {name: layer27, region: {type: box, min: [0.0135, -1, -1], max: [0.014, 1, 1]}}
      - {name: layer28, region: {type: box, min: [0.014, -1, -1], max: [0.0145, 1, 1]}}
      - {name: layer29, region: {type: box, min: [0.0145, -1, -1], max: [0.015, 1, 1]}}
      - {name: layer30, region: {type: box, min: [0.015, -1, -1], max: [0.0155, 1, 1]}}
      - {name: layer31, region: {type: box, min: [0.0155, -1, -1], max: [0.016, 1, 1]}}
      - {name: layer32, region: {type: box, min: [0.016, -1, -1], max: [0.0165, 1, 1]}}
      - {name: layer33, region: {type: box, min: [0.0165, -1, -1], max: [0.017, 1, 1]}}
      - {name: layer34, region: {type: box, min: [0.017, -1, -1], max: [0.0175, 1, 1]}}
      - {name: layer35, region: {type: box, min: [0.0175, -1, -1], max: [0.018, 1, 1]}}
      - {name: layer36, region: {type: box, min: [0.018, -1, -1], max: [0.0185, 1, 1]}}
      - {name: layer37, region: {type: box, min: [0.0185, -1, -1], max: [0.019, 1, 1]}}
      - {name: layer38, region: {type: box, min: [0.019, -1, -1], max: [0.0195, 1, 1]}}
      - {name: layer39, region: {type: box, min: [0.0195, -1, -1], max: [0.02, 1, 1]}}

# ---- PHYSICS ----------------------------------------------------------------------------------
modules:
  mechanics:
    mass_scaling: 100.0
    boundary_conditions:
      - {body: plate, set: left_grip, velocity: [-5.0, 0, 0]}   # m/s
      - {body: plate, set: right_grip, velocity: [5.0, 0, 0]}   # m/s
    initial_velocity:          # homogeneous stretching, m/s
      - {body: plate, set: layer0, velocity: [-4.875, 0, 0]}
      - {body: plate, set: layer1, velocity: [-4.625, 0, 0]}
      - {body: plate, set: layer2, velocity: [-4.375, 0, 0]}
      - {body: plate, set: layer3, velocity: [-4.125, 0, 0]}
      - {body: plate, set: layer4, velocity: [-3.875, 0, 0]}
      - {body: plate, set: layer5, velocity: [-3.625, 0, 0]}
      - {body: plate, set: layer6, velocity: [-3.375, 0, 0]}
      - {body: plate, set: layer7, velocity: [-3.125, 0, 0]}
      - {body: plate, set: layer8, velocity: [-2.875, 0, 0]}
      - {body: plate, set: layer9, velocity: [-2.625, 0, 0]}
      - {body: plate, set: layer10, velocity: [-2.375, 0, 0]}
      - {body: plate, set: layer11, velocity: [-2.125, 0, 0]}
      - {body: plate, set: layer12, velocity: [-1.875, 0, 0]}
      - {body: plate, set: layer13, velocity: [-1.625, 0, 0]}
      - {body: plate, set: layer14, velocity: [-1.375, 0, 0]}
      - {body: plate, set: layer15, velocity: [-1.125, 0, 0]}
      - {body: plate, set: layer16, velocity: [-0.875, 0, 0]}
      - {body: plate, set: layer17, velocity: [-0.625, 0, 0]}
      - {body: plate, set: layer18, velocity: [-0.375, 0, 0]}
      - {body: plate, set: layer19, velocity: [-0.125, 0, 0]}
      - {body: plate, set: layer20, velocity: [0.125, 0, 0]}
      - {body: plate, set: layer21, velocity: [0.375, 0, 0]}
      - {body: plate, set: layer22, velocity: [0.625, 0, 0]}
      - {body: plate, set: layer23, velocity: [0.875, 0, 0]}
      - {body: plate, set: layer24, velocity: [1.125, 0, 0]}
      - {body: plate, set: layer25, velocity: [1.375, 0, 0]}
      - {body: plate, set: layer26, velocity: [1.625, 0, 0]}
      - {body: plate, set: layer27, velocity: [1.875, 0, 0]}
      - {body: plate, set: layer28, velocity: [2.125, 0, 0]}
      - {body: plate, set: layer29, velocity: [2.375, 0, 0]}
      - {body: plate, set: layer30, velocity: [2.625, 0, 0]}
      - {body: plate, set: layer31, velocity: [2.875, 0, 0]}
      - {body: plate, set: layer32, velocity: [3.125, 0, 0]}
      - {body: plate, set: layer33, velocity: [3.375, 0, 0]}
      - {body: plate, set: layer34, velocity: [3.625, 0, 0]}
      - {body: plate, set: layer35, velocity: [3.875, 0, 0]}
      - {body: plate, set: layer36, velocity: [4.125, 0, 0]}
      - {body: plate, set: layer37, velocity: [4.375, 0, 0]}
      - {body: plate, set: layer38, velocity: [4.625, 0, 0]}
      - {body: plate, set: layer39, velocity: [4.875, 0, 0]}

# ---- TIME INTEGRATION: 4 mm elongation at 10 m/s ----------------------------------------------
time:
  end: 4.0e-4                     # s

# ---- OUTPUT -----------------------------------------------------------------------------------
output: {frames: false, checkpoint: false}
