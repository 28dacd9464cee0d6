# Extreme compression: a perfectly plastic block (6 x 6 x 6 mm, 10 x 10 x 10 particles) upset
# between two frictionless rigid dies; the top die moves down at 5 m/s. The suite sets the
# end time for a height reduction r of the gauge between the end-layer centres
# (g0 = 5.4 mm): die travel r g0, end = r g0 / (5 m/s); 70 % -> 7.56e-4 s, 85 % -> 9.18e-4 s.
# Reference (analytic): frictionless upsetting is homogeneous, so the plastic dissipation is
# W_p = sigma_y V ln(1 / (1 - r)) (V = 216 mm^3; the elastic strain sigma_y/E = 0.14 % is
# negligible), against summary.json mechanics.energy.plastic_dissipation_J; and the energy
# balance. Mass scaling 100 keeps it quasi-static (die speed / scaled wave speed < 1 %).
# Aluminium-like, perfectly plastic (E 70 GPa, nu 0.33, rho 2700, sigma_y 100 MPa). SI units.
title: Extreme compression, frictionless upsetting of a perfectly plastic block
units: SI

# ---- MATERIAL ---------------------------------------------------------------------------------
materials:
  - name: aluminium-pp
    density: 2700                 # kg/m^3
    elastic: {youngs_modulus: 70.0e+9, poisson_ratio: 0.33}   # Pa, 1
    flow_stress: {type: perfectly-plastic, yield_stress: 100.0e+6}   # Pa

# ---- DISCRETISATION ---------------------------------------------------------------------------
bodies:
  - name: block
    material: aluminium-pp
    geometry: {type: box, min: [-3.0e-3, -3.0e-3, 0], max: [3.0e-3, 3.0e-3, 6.0e-3]}
    spacing: 0.6e-3               # m

# ---- BOUNDARY CONDITIONS: the dies, faces at z = 0 and z = 6 mm ---------------------------------
tools:
  - {type: plane, name: bottom_die, point: [0, 0, 0], normal: [0, 0, 1], friction: 0.0}
  - {type: plane, name: top_die, point: [0, 0, 6.0e-3], normal: [0, 0, -1], friction: 0.0,
     velocity: [0, 0, -5.0]}      # m/s

# ---- PHYSICS ----------------------------------------------------------------------------------
modules:
  mechanics:
    mass_scaling: 100.0

# ---- TIME INTEGRATION -------------------------------------------------------------------------
time:
  end: 7.56e-4                    # s: 70 % reduction (the suite sets 85 %)

# ---- OUTPUT -----------------------------------------------------------------------------------
output: {frames: false, checkpoint: false}
