# Long time: 10^5 steps of a free elastic bar in axial vibration (3 x 3 x 12 particles, 1.5 x
# 1.5 x 6 mm), started with its halves moving apart at 1 m/s (zero net momentum), no artificial
# viscosity, no tools: nothing dissipates and nothing does work.
# Reference: conservation of energy. The energy drift is the balance error
# |E_kin + E_int + E_hg - E_kin0| / E_kin0 (summary.json mechanics.energy_balance_error with
# E_visc = E_contact = W = 0); required (issue 7): below 0.5 % after 10^5 steps.
# Steel: generic values (E 200 GPa, nu 0.3, rho 7800 kg/m^3), elastic only. SI units throughout.
title: Long time, elastic bar in free axial vibration, 1e5 steps
units: SI

# ---- MATERIAL ---------------------------------------------------------------------------------
materials:
  - name: steel
    density: 7800                 # kg/m^3
    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}   # Pa, 1
    flow_stress: {type: none}     # elastic only

# ---- DISCRETISATION ---------------------------------------------------------------------------
bodies:
  - name: bar
    material: steel
    geometry: {type: box, min: [0, 0, 0], max: [1.5e-3, 1.5e-3, 6.0e-3]}
    spacing: 0.5e-3               # m
    smoothing_ratio: 1.2          # h / spacing
    sets:
      - {name: lower, region: {type: box, min: [-1, -1, -1], max: [1, 1, 3.0e-3]}}
      - {name: upper, region: {type: box, min: [-1, -1, 3.0e-3], max: [1, 1, 1]}}

# ---- PHYSICS ----------------------------------------------------------------------------------
modules:
  mechanics:
    viscosity_alpha: 0.0          # nothing dissipates: the energy must be conserved
    # Half the default cfl 0.3: at 0.3 the hourglass penalty (coefficient 10) is close to its
    # own explicit limit and the energy error of the time integration (the integration defect
    # of energy_accounting.hpp, all of the imbalance here) grows to 5 % in ~54000 steps; at
    # 0.15 it stays bounded (the suite runs both).
    cfl: 0.15
    initial_velocity:
      - {body: bar, set: lower, velocity: [0, 0, -1.0]}   # m/s
      - {body: bar, set: upper, velocity: [0, 0, 1.0]}    # m/s

# ---- TIME INTEGRATION: 10^5 steps (about 1.5 ms, ~600 periods of the first axial mode) --------
time:
  end: 1.0                        # s, never reached: max_steps ends the run
  max_steps: 100000

# ---- OUTPUT -----------------------------------------------------------------------------------
output: {frames: false, checkpoint: false, history_every_steps: 1000}
