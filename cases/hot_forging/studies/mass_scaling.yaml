# Hot upsetting, coupled case at the coarse spacing 1.5 mm: the result does not depend on the
# mass-scaling factor (quasi-static), 1e6 to 1e8.
# Regenerate: ./build/tlsph study cases/hot_forging/studies/mass_scaling.yaml
case: ../coupled.yaml
output: mass_scaling
error_metric: forging.stress_strain_discrepancy_percent
error_label: "stress-strain discrepancy against FEM (RMS / peak) [%]"
metrics: forging.temperature_rise_discrepancy_percent,forging.final_die_force_kN,forging.final_centre_temperature_rise_K,forging.max_kinetic_internal_ratio,forging.max_kinetic_internal_ratio_past_1pct_strain,mechanics.energy_balance_error
families:
  - name: mass scaling (spacing 1.5 mm)
    settings:
      - {label: "1e6", set: "modules.mechanics.mass_scaling=1e6 bodies[0].spacing=1.5e-3 bodies[0].geometry.base=[0,0,-0.75e-3] bodies[0].geometry.length=16.5e-3"}
      - {label: "1e7", set: "modules.mechanics.mass_scaling=1e7 bodies[0].spacing=1.5e-3 bodies[0].geometry.base=[0,0,-0.75e-3] bodies[0].geometry.length=16.5e-3"}
      - {label: "1e8", set: "modules.mechanics.mass_scaling=1e8 bodies[0].spacing=1.5e-3 bodies[0].geometry.base=[0,0,-0.75e-3] bodies[0].geometry.length=16.5e-3"}
