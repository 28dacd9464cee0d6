# Hot upsetting, coupled case, at the spacing 0.5 mm (9800 particles): the finest point of the
# resolution study (resolution.yaml has 1.5, 1.0, 0.75 mm), kept apart because it takes
# 3-4.5 min on one core (session 20: 184 s isothermal, 257 s coupled).
# Regenerate: ./build/tlsph study cases/hot_forging/studies/fine_coupled.yaml
# The curves: /usr/bin/python3 cases/hot_forging/plot.py coupled cases/hot_forging/studies/fine_coupled/curves.png \
#   "cases/hot_forging/studies/resolution/runs/tlsph spacing_1.0mm=1.0 mm (1280)" \
#   "cases/hot_forging/studies/resolution/runs/tlsph spacing_0.75mm=0.75 mm (2940)" \
#   "cases/hot_forging/studies/fine_coupled/runs/tlsph spacing_0.5mm=0.5 mm (9796)"
case: ../coupled.yaml
output: fine_coupled
error_metric: forging.stress_strain_discrepancy_percent
error_label: "stress-strain discrepancy against FEM (RMS / peak) [%]"
metrics: forging.temperature_rise_discrepancy_percent,forging.stress_strain_max_discrepancy_percent,forging.temperature_rise_max_discrepancy_percent,forging.centre_plastic_strain_discrepancy_percent,forging.final_die_force_kN,forging.final_centre_temperature_rise_K,forging.max_kinetic_internal_ratio,forging.max_kinetic_internal_ratio_past_1pct_strain,mechanics.energy_balance_error
families:
  - name: tlsph spacing
    settings:
      - {label: "0.5mm", set: "bodies[0].spacing=0.5e-3 bodies[0].geometry.base=[0,0,-0.25e-3] bodies[0].geometry.length=15.5e-3"}
