# Hot upsetting on a cold, deformable anvil: the die chilling that rigid adiabatic dies leave
# out. An AA7075 billet (10 x 10 x 15 mm) at 673.15 K stands on a steel anvil (21 x 21 x 6 mm,
# elastic) at 293.15 K and is pressed by a rigid flat die moving down at 1 mm/s, to a closing of
# 3 mm (20 %) at t = 3 s. Heat crosses the billet-anvil contact through a gap conductance of
# 1e4 W/(m^2 K) (thermal boundary condition body_contact, physics/thermal/body_conductance.hpp);
# the die and the free surfaces are adiabatic. Coulomb friction 0.2 between the bodies and at
# the die; plastic and friction heating into conduction, thermal expansion, thermal softening,
# so the chilled foot of the billet is harder than its head. No reference: its test checks the
# heat balance across the contact (tests/verification/test_forging_case.cpp). SI units.
title: AA7075 billet at 673 K upset on a cold steel anvil, heat conduction across the contact
units: SI

# ---- MATERIALS --------------------------------------------------------------------------------
materials:
  - name: aa7075                  # as block_between_bars.yaml
    density: 2810                 # kg/m^3
    elastic: {youngs_modulus: 72.0e+9, poisson_ratio: 0.33}   # Pa
    flow_stress:                  # (527 + 676 ep^0.71) (1 - T*^1.61) MPa, T* over 293.15-908.15 K
      {type: johnson-cook, A: 527.0e+6, B: 676.0e+6, n: 0.71, C: 0.0, reference_strain_rate: 1.0,
       m: 1.61, reference_temperature: 293.15, melt_temperature: 908.15}
    thermal:
      conductivity: 130.0         # W/(m K)
      specific_heat: 960.0        # J/(kg K)
      expansion: 23.6e-6          # 1/K
      taylor_quinney: 0.9
  - name: tool_steel              # an H13-like die steel, kept elastic
    density: 7800                 # kg/m^3
    elastic: {youngs_modulus: 210.0e+9, poisson_ratio: 0.3}   # Pa
    flow_stress: {type: none}
    thermal:
      conductivity: 25.0          # W/(m K)
      specific_heat: 460.0        # J/(kg K)
      expansion: 11.0e-6          # 1/K

# ---- DISCRETISATION ---------------------------------------------------------------------------
bodies:
  - name: billet
    material: aa7075
    geometry: {type: box, min: [-5.0e-3, -5.0e-3, 0], max: [5.0e-3, 5.0e-3, 15.0e-3]}
    spacing: 1.0e-3               # m (1500 particles)
    initial_temperature: 673.15   # K (400 C)
  - name: anvil
    material: tool_steel
    # 21 x 21 x 6 mm: whole layers at 1 mm and at the test's 1.5 mm, so its top face touches
    # the billet at both
    geometry: {type: box, min: [-10.5e-3, -10.5e-3, -6.0e-3], max: [10.5e-3, 10.5e-3, 0]}
    spacing: 1.0e-3               # m (2646 particles); at most 2x the billet's (contact)
    initial_temperature: 293.15   # K
    sets:
      - {name: base, region: {type: box, min: [-1, -1, -1], max: [1, 1, -5.0e-3]}}

# ---- TOOLS: the die, touching the billet's top face at t = 0 ----------------------------------
tools:
  - {type: plane, name: die, point: [0, 0, 15.0e-3], normal: [0, 0, -1],
     velocity: [0, 0, -1.0e-3], friction: 0.2}

# ---- PHYSICS ----------------------------------------------------------------------------------
modules:
  mechanics:
    cfl: 0.5
    mass_scaling: 1.0e+7          # quasi-static, as coupled.yaml
    hourglass_coefficient: 0.0    # as coupled.yaml
    contact_damping: 0.1          # fraction of critical
    body_friction: 0.2
    boundary_conditions:
      - {body: anvil, set: base, vx: 0, vy: 0, vz: 0}   # the anvil's bottom layer held
  thermal:
    integrator: {type: arkode-dirk, rtol: 1.0e-6, atol: 1.0e-6}
    boundary_conditions:
      - {type: body_contact, body: billet, other_body: anvil, conductance: 1.0e+4}  # W/(m^2 K)
coupling:
  thermal_every_steps: 50
  exchanges:
    - {type: plastic-heating}
    - {type: friction-heating}
    - {type: thermal-expansion}
    - {type: temperature-dependent-yield}

# ---- TIME INTEGRATION -------------------------------------------------------------------------
time:
  end: 3.0                        # s: closing 3 mm
  progress_every_seconds: 10.0

# ---- OUTPUT -----------------------------------------------------------------------------------
output:
  frames_every_steps: 0
  frames_every_seconds: 0.25      # s
  history_every_steps: 50
