# Stiff heat conduction: a copper slab 8 mm thick at a spacing of 0.1 mm (81 particle layers
# across, 4 x 4 across the sides), faces held at 300 K from a uniform 400 K, sides adiabatic.
# Reference: the Fourier series of the slab with fixed faces (Carslaw & Jaeger §3.3; metric
# conduction-slab), L2 error over the particles relative to the 100 K range.
# The explicit stability limit of this lattice (the module's Lanczos estimate,
# summary.json thermal.explicit_stable_step_s) is 7.27e-5 s. The run covers 1000 limits
# (Fourier number 0.13, 35 K of the 100 K amplitude left); the suite (suite.yaml) sets coupling.window to 10, 100 and 1000 limits
# and the integrator, and summary.json reports the measured ratio (thermal.stiffness_ratio).
# Copper: handbook values (pure copper at 300 K: k 401 W/(m K), c 385 J/(kg K), rho 8960
# kg/m^3; not in ../../../shared/reference/materials.md). SI units throughout.
title: Stiff conduction, copper slab at 0.1 mm spacing
units: SI

# ---- MATERIAL ---------------------------------------------------------------------------------
materials:
  - name: copper
    density: 8960                 # kg/m^3
    thermal:
      conductivity: 401.0         # W/(m K)
      specific_heat: 385.0        # J/(kg K)

# ---- DISCRETISATION: first and last particle layers on the faces x = 0 and x = 8 mm ------------
bodies:
  - name: slab
    material: copper
    geometry: {type: box, min: [-0.05e-3, 0, 0], max: [8.05e-3, 0.4e-3, 0.4e-3]}
    spacing: 0.1e-3               # m
    initial_temperature: 400.0    # K
    sets:
      - {name: left, region: {type: box, min: [-1.0e-3, -1, -1], max: [0.025e-3, 1, 1]}}
      - {name: right, region: {type: box, min: [7.975e-3, -1, -1], max: [9.0e-3, 1, 1]}}

# ---- PHYSICS ----------------------------------------------------------------------------------
modules:
  thermal:
    integrator: {type: arkode-dirk}   # the suite sets the type (default tolerances)
    boundary_conditions:
      - {type: temperature, set: left, value: 300.0}    # K
      - {type: temperature, set: right, value: 300.0}   # K

# ---- TIME INTEGRATION: coupling window = 1000 explicit limits ----------------------------------
coupling:
  window: 7.27e-2                 # s
time:
  end: 7.27e-2                    # s, 1000 explicit limits

# ---- OUTPUT -----------------------------------------------------------------------------------
output: {frames: false, checkpoint: false}
metrics:
  - {type: conduction-slab, body: slab, axis: [1, 0, 0], face: 0.0, thickness: 8.0e-3,
     face_temperature: 300.0, initial_temperature: 400.0}
