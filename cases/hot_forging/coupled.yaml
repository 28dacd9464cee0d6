# Hot upsetting of an AA7075 cylinder, coupled variant (Ba & Gakwaya 2018, §8.2), against the
# CalculiX reference ../../../shared/reference/forging_fem (ctd_stick_adiab_heat_*.csv): D 10 mm, H 15 mm,
# 673.15 K initially, all surfaces adiabatic, both ORIGINAL end faces driven at 0.5 mm/s towards each
# other and sticking (radial velocity zero; no die contact, as in the reference) to 50 % height
# reduction at t = 7.5 s. Material: ../../../shared/reference/materials.md (AA7075 reference
# law: Johnson-Cook fit of 7075-T651, Brar et al. 2009, rate term off). SI units throughout.
#
# The driven end faces are particle layers whose centres lie ON the original faces z = 0 and
# z = H0 (the body is filled as a cylinder of length H0 + spacing from z = -spacing/2), as the
# FEM's driven nodes lie on them: the distance between the driven points is H0, not H0 - one
# spacing (the outer half layer is in the die). Changing the spacing therefore changes three
# keys (see studies/resolution.yaml): spacing s, geometry.base [0, 0, -s/2], geometry.length
# H0 + s.
title: Hot upsetting, AA7075, 673 K, coupled (plastic heating, conduction, expansion, softening), sticking, 50 % reduction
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
  - name: billet
    material: aa7075
    # layer centres at z = 0, s, ..., H0 = 15 mm (s = 1 mm: 16 layers, 10 particles across)
    geometry: {type: cylinder, base: [0, 0, -0.5e-3], axis: [0, 0, 1], radius: 5.0e-3, length: 16.0e-3}
    spacing: 1.0e-3               # m
    smoothing_ratio: 1.2          # h / spacing
    kernel: wendland-c2
    initial_temperature: 673.15   # K (400 C)
    sets:
      - {name: top, region: {type: box, min: [-6.0e-3, -6.0e-3, 14.9e-3], max: [6.0e-3, 6.0e-3, 15.1e-3]}}
      - {name: bottom, region: {type: box, min: [-6.0e-3, -6.0e-3, -0.1e-3], max: [6.0e-3, 6.0e-3, 0.1e-3]}}

# ---- BOUNDARY CONDITIONS: sticking end faces closing at 1 mm/s -------------------------------
modules:
  mechanics:
    cfl: 0.5
    # No hourglass penalty. The penalty of hourglass_control.hpp is of total form: it also
    # resists the smooth second gradient of the deformation, which the sticking ends make large
    # (a barrel), and it stiffens the upsetting: the stress-strain discrepancy against the FEM
    # is 20.5 / 10.4 / 6.3 % at coefficient 10 / 1 / 0 at spacing 1.5 mm, 11.9 / 5.6 / 2.5 %
    # at 1 mm (isothermal). Without it the runs stay stable and smooth (the corrected TL
    # gradient has no zero-energy mode on this lattice at these strains).
    hourglass_coefficient: 0.0
    # Quasi-static by mass scaling: the scaled wave speed is 6160 m/s / sqrt(1e7) = 1.9 m/s,
    # 3900 times the die speed; kinetic/internal energy ratio in history.csv (a study over the
    # factor is in the README).
    mass_scaling: 1.0e+7
    boundary_conditions:
      - {name: top_die, body: billet, set: top, velocity: [0, 0, -0.5e-3]}      # m/s
      - {name: bottom_die, body: billet, set: bottom, velocity: [0, 0, 0.5e-3]} # m/s

# ---- PHYSICS: plastic heating into conduction, thermal expansion, thermal softening ----------
  # Conduction inside the body (free surfaces adiabatic: no thermal boundary condition) over
  # windows of 50 mechanics steps (11 ms on average at s = 1 mm, 2.5 ms at the end, against a
  # conduction time R^2 / alpha ~ 0.5 s and an explicit limit of 2.5-3.5 ms): at most about 3.2
  # limits per window, so `auto` picks the explicit arkode-erk (it says so on stderr and in
  # summary.json thermal.integrator). arkode-dirk at the same tolerances, used before session
  # 20, gives the same discrepancies to 1e-4 points for about 7x the integration time (4.0
  # against 0.56 s at s = 1 mm on 2 threads).
  thermal:
    integrator: {type: auto, rtol: 1.0e-6, atol: 1.0e-6}
coupling:
  thermal_every_steps: 50
  exchanges:
    - {type: plastic-heating}               # beta = taylor_quinney 0.9, into heat_source
    - {type: thermal-expansion}             # from 673.15 K
    - {type: temperature-dependent-yield}

# ---- TIME INTEGRATION -------------------------------------------------------------------------
time:
  end: 7.5                        # s: 50 % height reduction
  progress_every_seconds: 10.0

# ---- OUTPUT -----------------------------------------------------------------------------------
output:
  frames_every_steps: 0
  frames_every_seconds: 0.75      # s
  history_every_steps: 50
metrics:
  - type: hot-upsetting
    body: billet
    top_set: top
    bottom_set: bottom
    top_condition: top_die
    bottom_condition: bottom_die
    axis: [0, 0, 1]
    centre: [0, 0, 7.5e-3]        # m
    initial_height: 15.0e-3       # m
    initial_diameter: 10.0e-3     # m
    reference_force: ../../../shared/reference/forging_fem/ctd_stick_adiab_heat_force_disp.csv
    reference_centre: ../../../shared/reference/forging_fem/ctd_stick_adiab_heat_centre.csv
    compare_temperature: true
