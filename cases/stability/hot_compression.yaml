# Stiff coupling: a hot-forging-like coupled compression. An AA7075 block (6 x 6 x 6 mm,
# 10 x 10 x 10 particles) at 673 K is upset by 50 % between rigid dies with Coulomb friction
# 0.3: plastic and friction heating, thermal softening and expansion, heat conduction. The
# thermal window (coupling.thermal_every_steps, set by the suite to 10, 100 and 1000 mechanics
# steps) is about 1.3, 13 and 130 thermal explicit limits (2.6 ms; summary.json
# thermal.stiffness_ratio gives the measured ratio).
# Reference: conservation of energy, thermal: the heat content change equals the plastic and
# friction heat put in (adiabatic dies: heat_content_change_J = plastic_heat_J +
# friction_heat_J); mechanical: the energy balance. The stroke takes 1.35 s (a press, not a
# hammer: conduction over the 6 mm block, L^2/alpha = 0.75 s, matters); mass scaling 10^8 makes
# it quasi-static at ~3900 steps (die speed / scaled wave speed 0.3 %).
# AA7075: ../../../shared/reference/materials.md (Johnson-Cook fit, rate term off). SI units.
title: Stiff coupling, hot compression of AA7075 with long thermal windows
units: SI

# ---- MATERIAL ---------------------------------------------------------------------------------
materials:
  - name: aa7075
    density: 2810                 # kg/m^3
    elastic: {youngs_modulus: 72.0e+9, poisson_ratio: 0.33}   # Pa, 1
    flow_stress: {type: johnson-cook, A: 527.0e+6, B: 676.0e+6, n: 0.71, C: 0.0,
                  m: 1.61, reference_temperature: 293.15, melt_temperature: 908.15}   # Pa, K
    thermal:
      conductivity: 130.0         # W/(m K)
      specific_heat: 960.0        # J/(kg K)
      expansion: 23.6e-6          # 1/K
      taylor_quinney: 0.9

# ---- DISCRETISATION ---------------------------------------------------------------------------
bodies:
  - name: billet
    material: aa7075
    geometry: {type: box, min: [-3.0e-3, -3.0e-3, 0], max: [3.0e-3, 3.0e-3, 6.0e-3]}
    spacing: 0.6e-3               # m
    initial_temperature: 673.0    # K

# ---- BOUNDARY CONDITIONS: the dies (adiabatic: no contact conductance), faces z = 0, 6 mm ------
tools:
  - {type: plane, name: bottom_die, point: [0, 0, 0], normal: [0, 0, 1], friction: 0.3}
  - {type: plane, name: top_die, point: [0, 0, 6.0e-3], normal: [0, 0, -1], friction: 0.3,
     velocity: [0, 0, -0.002]}    # m/s

# ---- PHYSICS ----------------------------------------------------------------------------------
modules:
  mechanics:
    mass_scaling: 1.0e+8
  thermal:
    integrator: {type: arkode-dirk, rtol: 1.0e-6, atol: 1.0e-6}
coupling:
  thermal_every_steps: 1000       # the suite sets 10, 100, 1000
  exchanges:
    - {type: plastic-heating}
    - {type: friction-heating}
    - {type: temperature-dependent-yield}
    - {type: thermal-expansion}

# ---- TIME INTEGRATION: 2.7 mm die travel (50 % of the 5.4 mm gauge) at 2 mm/s ----------------
time:
  end: 1.35                       # s

# ---- OUTPUT -----------------------------------------------------------------------------------
output: {frames: false, checkpoint: false}
