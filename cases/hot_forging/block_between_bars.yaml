# Hot forging variant of Ba & Gakwaya 2018, §8.2 as the paper describes it: "two rigid bars are
# deforming a deformable body at constant velocity". An AA7075 block (10 x 10 x 15 mm) at
# 673.15 K between two rigid cylindrical bars (radius 5 mm, axis along y, longer than the block),
# the top bar moving down and the bottom bar up at 0.5 mm/s each, to a closing of 6 mm at
# t = 6 s. Penalty contact with Coulomb friction 0.2, plastic heating and friction heating into
# conduction, thermal expansion, thermal softening. No reference: it shows the tools and the
# contact with the same material and coupling as the upsetting case (coupled.yaml); its test
# checks the balances (tests/verification/test_forging_case.cpp). SI units throughout.
title: AA7075 block at 673 K pressed between two rigid cylindrical bars (coupled)
units: SI

# ---- MATERIAL ---------------------------------------------------------------------------------
materials:
  - name: aa7075
    density: 2810                 # kg/m^3
    elastic:
      youngs_modulus: 72.0e+9     # Pa, held constant with temperature
      poisson_ratio: 0.33
    flow_stress:                  # (527 + 676 ep^0.71) (1 - T*^1.61) MPa, T* over 293.15-908.15 K
      type: johnson-cook
      A: 527.0e+6                 # Pa
      B: 676.0e+6                 # Pa
      n: 0.71
      C: 0.0                      # rate-independent
      reference_strain_rate: 1.0  # 1/s (unused with C = 0)
      m: 1.61
      reference_temperature: 293.15   # K
      melt_temperature: 908.15        # K
    thermal:
      conductivity: 130.0         # W/(m K)
      specific_heat: 960.0        # J/(kg K)
      expansion: 23.6e-6          # 1/K
      taylor_quinney: 0.9

# ---- DISCRETISATION ---------------------------------------------------------------------------
bodies:
  - name: block
    material: aa7075
    geometry: {type: box, min: [-5.0e-3, -5.0e-3, 0], max: [5.0e-3, 5.0e-3, 15.0e-3]}
    spacing: 1.0e-3               # m (1500 particles)
    smoothing_ratio: 1.2          # h / spacing
    kernel: wendland-c2
    initial_temperature: 673.15   # K (400 C)

# ---- TOOLS: two rigid bars across the block, touching its end faces at t = 0 ----------------
tools:
  - {type: cylinder, name: top_bar, base: [0, -8.0e-3, 20.0e-3], axis: [0, 1, 0], radius: 5.0e-3,
     length: 16.0e-3, velocity: [0, 0, -0.5e-3], friction: 0.2, temperature: 673.15}
  - {type: cylinder, name: bottom_bar, base: [0, -8.0e-3, -5.0e-3], axis: [0, 1, 0], radius: 5.0e-3,
     length: 16.0e-3, velocity: [0, 0, 0.5e-3], friction: 0.2, temperature: 673.15}

# ---- PHYSICS ----------------------------------------------------------------------------------
modules:
  mechanics:
    cfl: 0.5
    mass_scaling: 1.0e+7          # quasi-static, as in coupled.yaml (kinetic/internal in history)
    hourglass_coefficient: 0.0    # as in coupled.yaml (measured there)
    contact_damping: 0.1          # fraction of critical: damps the contact chatter of a line contact
  thermal:
    # As coupled.yaml: at most about 2 explicit limits per window, so auto picks arkode-erk
    # (6.8 s of time loop against 9.3 s with arkode-dirk, 2 threads, session 20).
    integrator: {type: auto, rtol: 1.0e-6, atol: 1.0e-6}
coupling:
  thermal_every_steps: 50
  exchanges:
    - {type: plastic-heating}
    - {type: friction-heating}
    - {type: thermal-expansion}
    - {type: temperature-dependent-yield}

# ---- TIME INTEGRATION -------------------------------------------------------------------------
time:
  end: 6.0                        # s: closing 6 mm
  progress_every_seconds: 10.0

# ---- OUTPUT -----------------------------------------------------------------------------------
output:
  frames_every_steps: 0
  frames_every_seconds: 0.5       # s
  history_every_steps: 50
