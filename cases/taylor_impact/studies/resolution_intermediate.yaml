# Two spacings between the resolution study's 0.51 and 0.25 mm, to see how D approaches its limit.
# Regenerate (about 3 min on one thread):
#   OMP_NUM_THREADS=1 ./build/tlsph study cases/taylor_impact/studies/resolution_intermediate.yaml
case: ../taylor_impact.yaml
output: resolution_intermediate
error_metric: taylor.error_percent
error_label: "error against experiment, eq. 73 [%]"
metrics: taylor.H_mm,taylor.D_mm,taylor.W_mm,mechanics.energy_balance_error,taylor.section.error_percent,taylor.section.H_mm,taylor.section.D_mm,taylor.section.W_mm
families:
  - name: tlsph spacing
    settings:
      - {label: "0.35mm", set: "bodies[0].spacing=0.35e-3"}
      - {label: "0.3mm", set: "bodies[0].spacing=0.3e-3"}
reference_points:
  - {label: "paper TL-SPH VUEL (2018 hardware)", wall_time_s: 23, error: 1.39}
  - {label: "paper Abaqus Eulerian SPH", wall_time_s: 336, error: 7.96}
