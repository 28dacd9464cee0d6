# Error against run time of the Taylor impact over resolution (about 1k to 70k particles).
# Regenerate (about 4 min on one thread): OMP_NUM_THREADS=1 ./build/tlsph study cases/taylor_impact/studies/resolution.yaml
# H, D, W: the case's surface measure; taylor.section.*: the former section measure, same states.
case: ../taylor_impact.yaml
output: resolution
error_metric: taylor.error_percent
error_label: "error against experiment, eq. 73 [%]"
metrics: taylor.H_mm,taylor.D_mm,taylor.W_mm,mechanics.energy_balance_error,taylor.section.error_percent,taylor.section.H_mm,taylor.section.D_mm,taylor.section.W_mm
families:
  - name: tlsph spacing
    settings:
      - {label: "1.1mm", set: "bodies[0].spacing=1.1e-3"}
      - {label: "0.75mm", set: "bodies[0].spacing=0.75e-3"}
      - {label: "0.51mm", set: "bodies[0].spacing=0.51e-3"}
      - {label: "0.25mm", set: "bodies[0].spacing=0.25e-3"}
reference_points:
  - {label: "paper TL-SPH VUEL (2018 hardware)", wall_time_s: 23, error: 1.39}
  - {label: "paper Abaqus Eulerian SPH", wall_time_s: 336, error: 7.96}
