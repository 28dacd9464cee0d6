# Sensitivity of the Taylor impact (H, D, W, eq. 73 error) to one numerical or material setting
# at a time, at the default resolution (spacing 0.51 mm, 8600 particles), one thread.
# Every family changes one key of ../taylor_impact.yaml. Measured around the case with Ganzenmuller
# hourglass control at alpha 10 (the default then; the case now ships alpha 0 after this study):
# every setting pins modules.mechanics.hourglass_coefficient=10 unless it sets it, so this file
# reproduces study.csv. "default" is that baseline. H, D, W are the surface measure (the case's
# metric); taylor.section.* is the former section measure of the same final state.
# Regenerate (about 5 min on one thread):
#   OMP_NUM_THREADS=1 ./build/tlsph study cases/taylor_impact/studies/sensitivity.yaml
# One family only: add --family NAME (see ./build/tlsph help study).
case: ../taylor_impact.yaml
output: sensitivity
error_metric: taylor.error_percent
error_label: "error against experiment, eq. 73 [%]"
metrics: taylor.H_mm,taylor.D_mm,taylor.W_mm,taylor.section.error_percent,taylor.section.D_mm,taylor.section.W_mm,mechanics.energy_balance_error,mechanics.energy.plastic_dissipation_J,mechanics.energy.hourglass_energy_J,mechanics.energy.viscous_dissipation_J,mechanics.energy.kinetic_energy_J,mechanics.bodies.rod.max_plastic_strain
families:
  - name: default
    settings:
      - {label: "baseline", set: "modules.mechanics.hourglass_coefficient=10"}
  # Ganzenmuller hourglass control (the paper's scheme had none, its §9); default 10, tangent.
  - name: hourglass alpha
    settings:
      - {label: "0", set: "modules.mechanics.hourglass_coefficient=0"}
      - {label: "1", set: "modules.mechanics.hourglass_coefficient=1"}
      - {label: "3", set: "modules.mechanics.hourglass_coefficient=3"}
      - {label: "30", set: "modules.mechanics.hourglass_coefficient=30"}
  - name: hourglass modulus
    settings:
      - {label: "youngs", set: "modules.mechanics.hourglass_coefficient=10 modules.mechanics.hourglass_modulus=youngs"}
  # Johnson-Cook rate coefficient (materials.md quotes 0.06, 'check its effect').
  - name: JC C
    settings:
      - {label: "0.03", set: "modules.mechanics.hourglass_coefficient=10 materials[0].flow_stress.C=0.03"}
      - {label: "0.1", set: "modules.mechanics.hourglass_coefficient=10 materials[0].flow_stress.C=0.1"}
  # Johnson-Cook reference temperature (materials.md: 293 K, some sources 273 K).
  - name: JC Tref
    settings:
      - {label: "273K", set: "modules.mechanics.hourglass_coefficient=10 materials[0].flow_stress.reference_temperature=273"}
  # Monaghan artificial viscosity, linear coefficient (default 0.1).
  - name: viscosity alpha
    settings:
      - {label: "0", set: "modules.mechanics.hourglass_coefficient=10 modules.mechanics.viscosity_alpha=0"}
      - {label: "0.5", set: "modules.mechanics.hourglass_coefficient=10 modules.mechanics.viscosity_alpha=0.5"}
  # Coulomb friction on the anvil (default 0; the paper does not say).
  - name: wall friction
    settings:
      - {label: "0.1", set: "modules.mechanics.hourglass_coefficient=10 tools[0].friction=0.1"}
      - {label: "0.3", set: "modules.mechanics.hourglass_coefficient=10 tools[0].friction=0.3"}
  - name: smoothing ratio
    settings:
      - {label: "1.5", set: "modules.mechanics.hourglass_coefficient=10 bodies[0].smoothing_ratio=1.5"}
  # Is plastic flow over at 100 us?
  - name: end time
    settings:
      - {label: "150us", set: "modules.mechanics.hourglass_coefficient=10 time.end=150e-6"}
reference_points:
  - {label: "paper TL-SPH VUEL (2018 hardware)", wall_time_s: 23, error: 1.39}
  - {label: "paper Abaqus Eulerian SPH", wall_time_s: 336, error: 7.96}
