# Extreme impact between bodies: the coarse rod of taylor_impact_extreme.yaml (1.1 mm, ~900
# particles) and its mirror image meet head-on through the contact between bodies
# (modules.mechanics.body_contact), each at the speed the suite sets (bodies[0] and bodies[1]
# initial_velocity). By symmetry each rod is taylor_impact_extreme.yaml's rod against its
# frictionless wall at that speed; the reference at every speed is the energy balance.
# Material data: ../../../shared/reference/materials.md.
# SI units throughout (m, s, kg, Pa, K).
title: Extreme impact between bodies, two Taylor rods at 1.1 mm spacing, head-on
units: SI

# ---- MATERIAL ---------------------------------------------------------------------------------
materials:
  - name: armco-iron
    density: 7870                 # kg/m^3
    elastic:
      youngs_modulus: 207.0e+9    # Pa
      poisson_ratio: 0.29
    flow_stress:                  # Johnson-Cook (Johnson & Cook 1983)
      type: johnson-cook
      A: 175.0e+6                 # Pa
      B: 380.0e+6                 # Pa
      n: 0.32
      C: 0.06
      reference_strain_rate: 1.0  # 1/s
      m: 0.55
      reference_temperature: 293.0  # K
      melt_temperature: 1811.0      # K
    thermal:
      conductivity: 80.0          # W/(m K)
      specific_heat: 452.0        # J/(kg K)
      expansion: 12.0e-6          # 1/K
      taylor_quinney: 0.9

# ---- DISCRETISATION: the impact faces meet at z = 0 ------------------------------------------
bodies:
  - name: rod
    material: armco-iron
    geometry: {type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 3.8e-3, length: 25.4e-3}
    spacing: 1.1e-3               # m
    smoothing_ratio: 1.2
    kernel: wendland-c2
    initial_velocity: [0, 0, -221.0]   # m/s
    initial_temperature: 293.0         # K
  - name: mirror
    material: armco-iron
    geometry: {type: cylinder, base: [0, 0, 0], axis: [0, 0, -1], radius: 3.8e-3, length: 25.4e-3}
    spacing: 1.1e-3
    smoothing_ratio: 1.2
    kernel: wendland-c2
    initial_velocity: [0, 0, 221.0]
    initial_temperature: 293.0

# ---- PHYSICS: mechanics (contact between the rods) with adiabatic plastic heating --------------
modules:
  mechanics:
    cfl: 0.3                      # the default, as taylor_impact_extreme.yaml
    body_contact: true            # the default, written out
coupling:
  exchanges:
    - {type: plastic-heating}     # no thermal module: local adiabatic heating

# ---- TIME INTEGRATION -------------------------------------------------------------------------
time:
  end: 100.0e-6                   # s, past the end of plastic flow

# ---- OUTPUT -----------------------------------------------------------------------------------
output:
  frames: false
  checkpoint: false
metrics:
  - {type: taylor-impact, body: rod, axis: [0, 0, 1], initial_length: 25.4e-3}
