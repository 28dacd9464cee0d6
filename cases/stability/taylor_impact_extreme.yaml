# Extreme impact: the Taylor impact of ../taylor_impact at a coarse 1.1 mm spacing (~900
# particles) so that the suite can run it at 221, 400 and 600 m/s (it sets
# bodies[0].initial_velocity). At 221 m/s the reference is the experiment (eq. 73 error, metric
# taylor; Ba & Gakwaya 2018, §8.1; experiment: Holmquist & Johnson 1991); at every speed the
# energy balance. Material data: ../../../shared/reference/materials.md.
# SI units throughout (m, s, kg, Pa, K).
title: Extreme impact, Taylor rod at 1.1 mm spacing (221, 400, 600 m/s)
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

# ---- DISCRETISATION ---------------------------------------------------------------------------
bodies:
  - name: rod
    material: armco-iron
    geometry: {type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 3.8e-3, length: 25.4e-3}
    spacing: 1.1e-3               # m (the default case: 0.51e-3)
    smoothing_ratio: 1.2          # h / spacing (support 2h = 2.4 spacings)
    kernel: wendland-c2
    initial_velocity: [0, 0, -221.0]   # m/s
    initial_temperature: 293.0         # K

# ---- BOUNDARY CONDITIONS: the rigid wall the rod hits (its face is at z = 0) -------------------
tools:
  - {type: plane, name: wall, point: [0, 0, 0], normal: [0, 0, 1], friction: 0.0}

# ---- PHYSICS: mechanics with adiabatic plastic heating and thermal softening -------------------
modules:
  mechanics:
    cfl: 0.3                      # the default; the shipped case runs 0.5 (see suite.yaml)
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
