# Discretisation extreme: a one-particle-thick layer (a 5 x 5 mm plate, 10 x 10 x 1 particles).
# The corrected gradient needs neighbours spread in three directions; in a single layer the
# correction matrix sum V_j grad W_ij (X_j - X_i)^T has no z row and is singular, so the case
# is expected to be refused at set-up with a message naming the body and the particle, not to
# run into garbage. Reference: none (a refusal). Steel: generic values. SI units throughout.
title: Discretisation extreme, one-particle-thick layer
units: SI

# ---- MATERIAL ---------------------------------------------------------------------------------
materials:
  - name: steel
    density: 7800                 # kg/m^3
    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}   # Pa, 1
    flow_stress: {type: none}

# ---- DISCRETISATION ---------------------------------------------------------------------------
bodies:
  - name: layer
    material: steel
    geometry: {type: box, min: [0, 0, 0], max: [5.0e-3, 5.0e-3, 0.5e-3]}
    spacing: 0.5e-3               # m

# ---- PHYSICS ----------------------------------------------------------------------------------
modules:
  mechanics:
    initial_velocity:
      - {body: layer, velocity: [0, 0, 1.0]}   # m/s

# ---- TIME INTEGRATION -------------------------------------------------------------------------
time:
  end: 1.0e-6                     # s

# ---- OUTPUT -----------------------------------------------------------------------------------
output: {frames: false, checkpoint: false}
