# Hot upsetting, coupled case (plastic heating, conduction, expansion, softening): discrepancy
# against the FEM reference over resolution (three spacings: 350, 1280, 2940 particles).
# Regenerate: ./build/tlsph study cases/hot_forging/studies/resolution.yaml
# then the curves beside the FEM's (curves.png), from the repository root:
#   R=cases/hot_forging/studies/resolution/runs; /usr/bin/python3 cases/hot_forging/plot.py coupled \
#     cases/hot_forging/studies/resolution/curves.png "$R/tlsph spacing_1.5mm=1.5 mm (352)" \
#     "$R/tlsph spacing_1.0mm=1.0 mm (1280)" "$R/tlsph spacing_0.75mm=0.75 mm (2940)"
# (the driven layers sit on the end faces: each spacing s sets base -s/2 and length H0 + s).
case: ../coupled.yaml
output: resolution
error_metric: forging.stress_strain_discrepancy_percent
error_label: "stress-strain discrepancy against FEM (RMS / peak) [%]"
metrics: forging.temperature_rise_discrepancy_percent,forging.stress_strain_max_discrepancy_percent,forging.temperature_rise_max_discrepancy_percent,forging.centre_plastic_strain_discrepancy_percent,forging.final_die_force_kN,forging.final_centre_temperature_rise_K,forging.max_kinetic_internal_ratio,forging.max_kinetic_internal_ratio_past_1pct_strain,mechanics.energy_balance_error
families:
  - name: tlsph spacing
    settings:
      - {label: "1.5mm", set: "bodies[0].spacing=1.5e-3 bodies[0].geometry.base=[0,0,-0.75e-3] bodies[0].geometry.length=16.5e-3"}
      - {label: "1.0mm", set: "bodies[0].spacing=1.0e-3 bodies[0].geometry.base=[0,0,-0.5e-3] bodies[0].geometry.length=16.0e-3"}
      - {label: "0.75mm", set: "bodies[0].spacing=0.75e-3 bodies[0].geometry.base=[0,0,-0.375e-3] bodies[0].geometry.length=15.75e-3"}
