# Thermal integrators on the stiff conduction case (cases/stability/copper_slab.yaml: copper at
# 0.1 mm, explicit limit 7.27e-5 s), one coupling window of 1000 explicit limits (0.0727 s):
# error against the Fourier series (metric conduction-slab, largest of the range and amplitude
# errors, as fractions) against wall time, one line per integrator over its tolerance (ARKODE
# rtol) or sub-step (forward Euler; its stable limit is 7.27e-5 s). At tight tolerances every
# integrator reaches the spatial error of the 81 layers (2.5e-4 of the range, 7.3e-4 of the
# amplitude), the floor of this plot. arkode-dirk runs with its default preconditioner
# (jacobi) unless the family says pairwise-cholesky or truncated-cholesky. The wall time
# includes the set-up and the explicit-limit estimate every run shares (about 0.15 s);
# thermal.integration_time_s is the integrator's own time, the cost compared in issue 8.
# Regenerate: OMP_NUM_THREADS=1 ./build/tlsph study cases/stability/studies/thermal_integrators.yaml
case: ../copper_slab.yaml
output: thermal_integrators
error_metric: conduction_slab.error_of_range
error_label: "L2 error against the Fourier series / range (1)"
metrics: conduction_slab.error_of_amplitude,thermal.stiffness_ratio,thermal.integration_time_s,thermal.integrator.steps,thermal.integrator.linear_iterations
families:
  - name: arkode-dirk
    settings:
      - {label: "rtol 1e-2", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.rtol=1e-2 coupling.window=0.0727"}
      - {label: "rtol 1e-3", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.rtol=1e-3 coupling.window=0.0727"}
      - {label: "rtol 1e-4", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.rtol=1e-4 coupling.window=0.0727"}
      - {label: "rtol 1e-6", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.rtol=1e-6 coupling.window=0.0727"}
  - name: arkode-dirk order 3
    settings:
      - {label: "rtol 1e-2", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.order=3 modules.thermal.integrator.rtol=1e-2 coupling.window=0.0727"}
      - {label: "rtol 1e-3", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.order=3 modules.thermal.integrator.rtol=1e-3 coupling.window=0.0727"}
      - {label: "rtol 1e-4", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.order=3 modules.thermal.integrator.rtol=1e-4 coupling.window=0.0727"}
  - name: arkode-dirk order 3, pairwise-cholesky
    settings:
      - {label: "rtol 1e-2", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.order=3 modules.thermal.integrator.preconditioner=pairwise-cholesky modules.thermal.integrator.rtol=1e-2 coupling.window=0.0727"}
      - {label: "rtol 1e-3", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.order=3 modules.thermal.integrator.preconditioner=pairwise-cholesky modules.thermal.integrator.rtol=1e-3 coupling.window=0.0727"}
      - {label: "rtol 1e-4", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.order=3 modules.thermal.integrator.preconditioner=pairwise-cholesky modules.thermal.integrator.rtol=1e-4 coupling.window=0.0727"}
  - name: arkode-dirk order 3, truncated-cholesky
    settings:
      - {label: "rtol 1e-2", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.order=3 modules.thermal.integrator.preconditioner=truncated-cholesky modules.thermal.integrator.rtol=1e-2 coupling.window=0.0727"}
      - {label: "rtol 1e-3", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.order=3 modules.thermal.integrator.preconditioner=truncated-cholesky modules.thermal.integrator.rtol=1e-3 coupling.window=0.0727"}
      - {label: "rtol 1e-4", set: "modules.thermal.integrator.type=arkode-dirk modules.thermal.integrator.order=3 modules.thermal.integrator.preconditioner=truncated-cholesky modules.thermal.integrator.rtol=1e-4 coupling.window=0.0727"}
  - name: arkode-imex
    settings:
      - {label: "rtol 1e-2", set: "modules.thermal.integrator.type=arkode-imex modules.thermal.integrator.rtol=1e-2 coupling.window=0.0727"}
      - {label: "rtol 1e-3", set: "modules.thermal.integrator.type=arkode-imex modules.thermal.integrator.rtol=1e-3 coupling.window=0.0727"}
      - {label: "rtol 1e-4", set: "modules.thermal.integrator.type=arkode-imex modules.thermal.integrator.rtol=1e-4 coupling.window=0.0727"}
      - {label: "rtol 1e-6", set: "modules.thermal.integrator.type=arkode-imex modules.thermal.integrator.rtol=1e-6 coupling.window=0.0727"}
  - name: arkode-erk
    settings:
      - {label: "rtol 1e-2", set: "modules.thermal.integrator.type=arkode-erk modules.thermal.integrator.rtol=1e-2 coupling.window=0.0727"}
      - {label: "rtol 1e-4", set: "modules.thermal.integrator.type=arkode-erk modules.thermal.integrator.rtol=1e-4 coupling.window=0.0727"}
      - {label: "rtol 1e-6", set: "modules.thermal.integrator.type=arkode-erk modules.thermal.integrator.rtol=1e-6 coupling.window=0.0727"}
  - name: forward-euler
    settings:
      - {label: "substep 7e-5 s", set: "modules.thermal.integrator.type=forward-euler modules.thermal.integrator.substep=7e-5 coupling.window=0.0727"}
      - {label: "substep 3.5e-5 s", set: "modules.thermal.integrator.type=forward-euler modules.thermal.integrator.substep=3.5e-5 coupling.window=0.0727"}
      - {label: "substep 1e-5 s", set: "modules.thermal.integrator.type=forward-euler modules.thermal.integrator.substep=1e-5 coupling.window=0.0727"}
