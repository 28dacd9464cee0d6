# Symmetric Taylor impact: two identical Armco iron rods meet head-on at 2 x 221 m/s. By
# symmetry their interface stays a plane that no particle crosses and along which the
# frictionless contact exerts no shear: each rod deforms as the rod of taylor_impact.yaml does
# against its frictionless rigid wall. The rods touch through the contact between bodies
# (modules.mechanics.body_contact, on by default), not through a tool: this case checks that
# contact against the wall case and the experiment (tests/verification/test_body_contact_taylor.cpp).
# SI units throughout (m, s, kg, Pa, K).
title: Symmetric Taylor impact, two Armco iron rods at 221 m/s each, head-on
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
      C: 0.06                     # the one value materials.md quotes (studies/sensitivity: 0.03 / 0.1)
      reference_strain_rate: 1.0  # 1/s
      m: 0.55
      reference_temperature: 293.0  # K; quoted (some sources 273 K, which makes the rod 9 % softer at 293 K)
      melt_temperature: 1811.0      # K
    thermal:
      conductivity: 80.0          # W/(m K)
      specific_heat: 452.0        # J/(kg K)
      expansion: 12.0e-6          # 1/K
      taylor_quinney: 0.9

# ---- DISCRETISATION: the rods' impact faces meet at z = 0 --------------------------------------
bodies:
  - name: rod
    material: armco-iron
    geometry: {type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 3.8e-3, length: 25.4e-3}
    spacing: 0.51e-3              # m; 8600 particles a rod, as taylor_impact.yaml
    smoothing_ratio: 1.2
    kernel: wendland-c2
    initial_velocity: [0, 0, -221.0]   # m/s
    initial_temperature: 293.0         # K
  - name: mirror
    material: armco-iron
    geometry: {type: cylinder, base: [0, 0, 0], axis: [0, 0, -1], radius: 3.8e-3, length: 25.4e-3}
    spacing: 0.51e-3
    smoothing_ratio: 1.2
    kernel: wendland-c2
    initial_velocity: [0, 0, 221.0]
    initial_temperature: 293.0

# ---- PHYSICS: mechanics with adiabatic plastic heating and thermal softening -------------------
modules:
  mechanics:
    cfl: 0.5                      # the step also scales with sqrt(smallest stretch)
    # No hourglass penalty, as the paper's scheme (its §9 leaves hourglass control to future
    # work). studies/sensitivity: at 0.51 mm alpha 0 / 1 / 3 / 10 / 30 give D 12.46 / 12.44 /
    # 12.40 / 12.30 / 12.06 mm (H, W within 0.03 mm): the total-form penalty stiffens the impact
    # face, a discretisation error (at 0.25 mm alpha 10 still takes 0.13 mm off D: 12.99
    # against 13.12 mm). A numerical choice, not calibration: it is not tuned to the experiment.
    hourglass_coefficient: 0.0
    body_contact: true            # the default, written out: the rods meet through it
coupling:
  exchanges:
    - {type: plastic-heating}     # no thermal module: local adiabatic heating

# ---- TIME INTEGRATION -------------------------------------------------------------------------
time:
  end: 100.0e-6                   # s, past the end of plastic flow

# ---- OUTPUT -----------------------------------------------------------------------------------
output:
  frames_every_steps: 200
  history_every_steps: 20
metrics:
  # extent: surface: the reference surface carried by the boundary particles' F (taylor_metrics.hpp);
  # the former default (section: each layer as a uniformly filled disc) reads the mushroomed
  # impact face too wide (7 % at 0.51 mm, 10 % at 0.25 mm) and is reported beside it.
  - {type: taylor-impact, body: rod, axis: [0, 0, 1], initial_length: 25.4e-3, extent: surface}
