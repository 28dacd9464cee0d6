# Very soft and very stiff contact: an elastic steel cube (6 x 6 x 6 particles, 3 mm) hits a
# rigid frictionless wall at 10 m/s and bounces off. The suite sets modules.mechanics.
# contact_penalty to 0.01 (soft: k = 0.01 E spacing per particle) and 100 (stiff).
# The stable step of the mechanics follows the sound speed only; a penalty spring of stiffness
# k on a particle of mass m = rho s^3 is stable for dt < 2 sqrt(m/k) = 2 s / (c sqrt(penalty)),
# which at penalty 100 is 0.2 s/c, below the step 0.3 * 1.2 s/c: the stiff contact is expected
# to become unstable and be stopped; the soft one to bounce with a penetration of
# v sqrt(m_column / k) ~ 0.02 mm.
# Reference: conservation of energy (elastic body, frictionless wall: the balance error).
# Steel: generic values (E 200 GPa, nu 0.3, rho 7800 kg/m^3). SI units throughout.
title: Contact stiffness extremes, elastic cube bouncing off a wall at 10 m/s
units: SI

# ---- MATERIAL ---------------------------------------------------------------------------------
materials:
  - name: steel
    density: 7800                 # kg/m^3
    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}   # Pa, 1
    flow_stress: {type: none}

# ---- DISCRETISATION ---------------------------------------------------------------------------
bodies:
  - name: cube
    material: steel
    geometry: {type: box, min: [0, 0, 0.1e-3], max: [3.0e-3, 3.0e-3, 3.1e-3]}
    spacing: 0.5e-3               # m
    initial_velocity: [0, 0, -10.0]   # m/s

# ---- BOUNDARY CONDITIONS: the wall (its face is at z = 0) ---------------------------------------
tools:
  - {type: plane, name: wall, point: [0, 0, 0], normal: [0, 0, 1], friction: 0.0}

# ---- PHYSICS ----------------------------------------------------------------------------------
modules:
  mechanics:
    viscosity_alpha: 0.0          # elastic bounce: the energy must be conserved
    contact_penalty: 1.0          # the suite sets 0.01 and 100

# ---- TIME INTEGRATION: approach (10 us), contact, rebound ---------------------------------------
time:
  end: 40.0e-6                    # s

# ---- OUTPUT -----------------------------------------------------------------------------------
output: {frames: false, checkpoint: false}
