# The stability suite of issue 7: every entry is a case file of this folder, the overrides that
# make the stress case, and the verdict expected of it. Run it and write report.md + report.csv:
#   python3 tools/stability_suite.py            (from the repository root; build/tlsph first)
#   python3 tools/stability_suite.py --fast --report-dir DIR   (the CI subset, `fast: true`)
# expect.verdict: stable (exit 0; `error`, a formula over summary.json values v('a.b'), at most
# max_error; the energy-balance error at most max_energy_error), unstable (exit 4, the
# diagnosis contains every phrase of `diagnosis`) or rejected (exit 2/3 at set-up, likewise).
# Bounds are stated with their reason; none was loosened to pass. SI units; errors are
# fractions (0.01 = 1 %).
cases:
  # ---- stiff conduction: copper slab, 0.1 mm, windows of 10, 100, 1000 explicit limits -------
  # Reference: Fourier series (metric conduction-slab). Bound (issue 7): within 1 % of the range
  # and of the amplitude left at the end. The spatial error at 81 layers is 0.025 % of the range.
  - name: copper_slab_arkode_dirk_10x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=arkode-dirk", "coupling.window=0.000727"]
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_arkode_dirk_100x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=arkode-dirk", "coupling.window=0.00727"]
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_arkode_dirk_1000x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=arkode-dirk", "coupling.window=0.0727"]
    fast: true
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_arkode_imex_10x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=arkode-imex", "coupling.window=0.000727"]
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_arkode_imex_100x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=arkode-imex", "coupling.window=0.00727"]
    fast: true
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_arkode_imex_1000x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=arkode-imex", "coupling.window=0.0727"]
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_arkode_erk_10x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=arkode-erk", "coupling.window=0.000727"]
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_arkode_erk_100x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=arkode-erk", "coupling.window=0.00727"]
    fast: true
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_arkode_erk_1000x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=arkode-erk", "coupling.window=0.0727"]
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_forward_euler_10x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=forward-euler", "coupling.window=0.000727"]
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_forward_euler_100x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=forward-euler", "coupling.window=0.00727"]
    fast: true
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_forward_euler_1000x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=forward-euler", "coupling.window=0.0727"]
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_auto_10x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=auto", "coupling.window=0.000727"]
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_auto_100x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=auto", "coupling.window=0.00727"]
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_auto_1000x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=auto", "coupling.window=0.0727"]
    fast: true
    expect:
      verdict: stable
      reference: "Fourier series"
      error: "max(v('metrics.conduction_slab.error_of_range'), v('metrics.conduction_slab.error_of_amplitude'))"
      max_error: 0.01
  - name: copper_slab_forward_euler_one_step_10x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=forward-euler", "modules.thermal.integrator.substep=1.0", "coupling.window=0.000727"]
    fast: true
    expect:
      verdict: unstable
      diagnosis: ["quantity temperature", "x the explicit limit", "use arkode-dirk"]
      why: >-
        forward Euler with one step per window (the paper's scheme) amplifies the highest mode by ~1.8 r - 1 per window
  - name: copper_slab_forward_euler_one_step_100x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=forward-euler", "modules.thermal.integrator.substep=1.0", "coupling.window=0.00727"]
    expect:
      verdict: unstable
      diagnosis: ["quantity temperature", "x the explicit limit", "use arkode-dirk"]
      why: >-
        forward Euler with one step per window (the paper's scheme) amplifies the highest mode by ~1.8 r - 1 per window
  - name: copper_slab_forward_euler_one_step_1000x
    case: copper_slab.yaml
    set: ["modules.thermal.integrator.type=forward-euler", "modules.thermal.integrator.substep=1.0", "coupling.window=0.0727"]
    expect:
      verdict: unstable
      diagnosis: ["quantity temperature", "x the explicit limit", "use arkode-dirk"]
      why: >-
        forward Euler with one step per window (the paper's scheme) amplifies the highest mode by ~1.8 r - 1 per window

  # ---- stiff coupling: hot compression of AA7075, thermal windows of ~1, ~10, ~100 limits ------
  # Reference: the thermal energy balance (adiabatic dies: the heat content change equals the
  # plastic and friction heat). The conduction operator conserves heat to round-off
  # (conduction_operator.hpp) and a Runge-Kutta step y + h sum b_i f(z_i) keeps linear
  # invariants whatever the accuracy of its stages: bound 1e-6 for arkode-dirk (measured
  # 1e-13), and for arkode-erk (also what auto picks at ~100x; measured 1.2e-13). Until
  # session 20 arkode-erk conserved heat only to about its tolerance (7.8e-6 at rtol 1e-6,
  # 1.5e-8 at rtol 1e-9) and had a bound of 1e-4: ERKStep took the first stage of each window
  # from the last right-hand side of the one before, with the old window's sources; it now
  # restarts every window (ThermalConservation.EachWindowIntegratesItsOwnSources).
  # Mechanical balance: 1 %.
  - name: hot_compression_dirk_window_10_steps
    case: hot_compression.yaml
    set: ["coupling.thermal_every_steps=10"]
    expect:
      verdict: stable
      reference: "thermal energy balance"
      error: "abs(v('thermal.heat_content_change_J') / (v('coupling.plastic_heat_J') + v('coupling.friction_heat_J')) - 1)"
      max_error: 1.0e-6
      max_energy_error: 0.01
  - name: hot_compression_dirk_window_100_steps
    case: hot_compression.yaml
    set: ["coupling.thermal_every_steps=100"]
    expect:
      verdict: stable
      reference: "thermal energy balance"
      error: "abs(v('thermal.heat_content_change_J') / (v('coupling.plastic_heat_J') + v('coupling.friction_heat_J')) - 1)"
      max_error: 1.0e-6
      max_energy_error: 0.01
  - name: hot_compression_dirk_window_1000_steps
    case: hot_compression.yaml
    set: ["coupling.thermal_every_steps=1000"]
    fast: true
    expect:
      verdict: stable
      reference: "thermal energy balance"
      error: "abs(v('thermal.heat_content_change_J') / (v('coupling.plastic_heat_J') + v('coupling.friction_heat_J')) - 1)"
      max_error: 1.0e-6
      max_energy_error: 0.01
  - name: hot_compression_erk_window_1000_steps
    case: hot_compression.yaml
    set: ["modules.thermal.integrator={type: arkode-erk}", "coupling.thermal_every_steps=1000"]
    expect:
      verdict: stable
      reference: "thermal energy balance"
      error: "abs(v('thermal.heat_content_change_J') / (v('coupling.plastic_heat_J') + v('coupling.friction_heat_J')) - 1)"
      max_error: 1.0e-6
      max_energy_error: 0.01
  - name: hot_compression_auto_window_1000_steps
    case: hot_compression.yaml
    set: ["modules.thermal.integrator={type: auto}", "coupling.thermal_every_steps=1000"]
    expect:
      verdict: stable
      reference: "thermal energy balance"
      error: "abs(v('thermal.heat_content_change_J') / (v('coupling.plastic_heat_J') + v('coupling.friction_heat_J')) - 1)"
      max_error: 1.0e-6
      max_energy_error: 0.01
  - name: hot_compression_forward_euler_one_step_window_100_steps
    case: hot_compression.yaml
    set: ["modules.thermal.integrator={type: forward-euler, substep: 10.0}", "coupling.thermal_every_steps=100"]
    expect:
      verdict: unstable
      diagnosis: ["quantity temperature", "x the explicit limit", "use arkode-dirk"]
  - name: hot_compression_forward_euler_one_step_window_1000_steps
    case: hot_compression.yaml
    set: ["modules.thermal.integrator={type: forward-euler, substep: 10.0}", "coupling.thermal_every_steps=1000"]
    fast: true
    expect:
      verdict: unstable
      diagnosis: ["quantity temperature", "x the explicit limit", "use arkode-dirk"]

  # ---- extreme impact: Taylor rod, Armco iron ----------------------------------------------------
  # 221 m/s at 0.75 mm (2720 particles) against the experiment (eq. 73). Bound 5 %: the default
  # 0.51 mm case is held to 3 % (tests/verification/test_taylor_case.cpp) and the error halves
  # with the spacing (1.1, 0.75, 0.51 mm: 8.2, 4.1, 2.1 %). The faster impacts at 1.1 mm, with
  # the energy balance (1 %) as their reference.
  - name: taylor_221_m_s
    case: taylor_impact_extreme.yaml
    set: ["bodies[0].spacing=0.75e-3"]
    expect:
      verdict: stable
      reference: "experiment (Holmquist & Johnson 1991), eq. 73"
      error: "v('metrics.taylor.error_percent') / 100"
      max_error: 0.05
      max_energy_error: 0.01
  - name: taylor_221_m_s_coarse
    case: taylor_impact_extreme.yaml
    fast: true
    expect:
      verdict: stable
      reference: "energy balance"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01
  - name: taylor_400_m_s
    case: taylor_impact_extreme.yaml
    set: ["bodies[0].initial_velocity=[0, 0, -400]"]
    expect:
      verdict: stable
      reference: "energy balance"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01
  - name: taylor_400_m_s_cfl_0.5
    case: taylor_impact_extreme.yaml
    set: ["bodies[0].initial_velocity=[0, 0, -400]", "modules.mechanics.cfl=0.5"]
    fast: true
    expect:
      verdict: unstable
      diagnosis: ["energy balance error", "reduce cfl"]
      why: >-
        the shipped Taylor case runs cfl 0.5, stable at 221 m/s; at 400 m/s the face particles are crushed (plastic strain > 20) and the step is too large
  - name: taylor_600_m_s
    case: taylor_impact_extreme.yaml
    set: ["bodies[0].initial_velocity=[0, 0, -600]"]
    expect:
      verdict: unstable
      diagnosis: ["energy balance error", "fastest particle", "reduce cfl"]
      why: >-
        at 600 m/s the method stops at cfl 0.3: energy grows at the crushed face
  - name: taylor_600_m_s_cfl_0.15
    case: taylor_impact_extreme.yaml
    set: ["bodies[0].initial_velocity=[0, 0, -600]", "modules.mechanics.cfl=0.15"]
    expect:
      verdict: stable
      reference: "energy balance"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01
      why: >-
        the hint of the 600 m/s stop (reduce cfl) taken: at cfl 0.15 the run completes
  # ---- extreme impact between bodies: two coarse rods head-on (symmetric_rods_extreme.yaml) -
  # Reference: the energy balance (1 %), as the rod against the wall above at the same speed.
  - name: symmetric_rods_400_m_s
    case: symmetric_rods_extreme.yaml
    set: ["bodies[0].initial_velocity=[0, 0, -400]", "bodies[1].initial_velocity=[0, 0, 400]"]
    expect:
      verdict: stable
      reference: "energy balance"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01
      why: >-
        each rod is taylor_400_m_s's against its wall (H 12.39 mm in both); the closest pair comes to 0.75 of its contact distance, above the 0.5 at which the run stops
  - name: symmetric_rods_soft_contact
    case: symmetric_rods_extreme.yaml
    set: ["modules.mechanics.contact_penalty=1.0e-4"]
    fast: true
    expect:
      verdict: unstable
      diagnosis: ["penetration", "bodies 'rod' and 'mirror'", "did not hold them apart", "raise contact_penalty"]
      why: >-
        a contact 10^4 times too soft lets the rods into each other: the run stops when two centres come within half their contact distance
  - name: taylor_tilted_wall_10_deg
    case: taylor_tilted_wall.yaml
    expect:
      verdict: stable
      reference: "energy balance"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01

  # ---- extreme compression: frictionless upsetting, perfectly plastic -------------------------
  # Reference: W_p = sigma_y V ln(1/(1-r)) (homogeneous quasi-static flow). Bound 5 %: the run
  # is quasi-static only approximately (its kinetic energy, in summary.json, is a few % of the
  # work at 70 % and grows as the block thins).
  - name: upsetting_70_percent
    case: upsetting.yaml
    set: ["time.end=7.56e-4"]
    fast: true
    expect:
      verdict: stable
      reference: "analytic plastic work sigma_y V ln(1/(1-r))"
      error: "abs(v('mechanics.energy.plastic_dissipation_J') / (100e6 * 216e-9 * log(1 / (1 - 0.7))) - 1)"
      max_error: 0.05
      max_energy_error: 0.01
  - name: upsetting_85_percent
    case: upsetting.yaml
    set: ["time.end=9.18e-4"]
    expect:
      verdict: stable
      reference: "analytic plastic work sigma_y V ln(1/(1-r))"
      error: "abs(v('mechanics.energy.plastic_dissipation_J') / (100e6 * 216e-9 * log(1 / (1 - 0.85))) - 1)"
      max_error: 0.05
      max_energy_error: 0.01

  # ---- tension: bar to 50 % (necking), plate with a hole to 20 % ------------------------------
  # Reference: the energy balance (1 %).
  - name: tension_bar_50_percent
    case: tension_bar.yaml
    fast: true
    expect:
      verdict: stable
      reference: "energy balance"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01
  - name: plate_with_hole_20_percent
    case: plate_with_hole.yaml
    expect:
      verdict: stable
      reference: "energy balance"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01

  # ---- long time: 10^5 steps of elastic vibration -------------------------------------------
  # Reference: conservation; the drift (balance error) must stay below 0.5 % (issue 7).
  - name: elastic_vibration_1e5_steps
    case: elastic_vibration.yaml
    fast: true
    expect:
      verdict: stable
      reference: "energy conservation"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.005
      max_energy_error: 0.005
  - name: elastic_vibration_1e5_steps_cfl_0.3
    case: elastic_vibration.yaml
    set: ["modules.mechanics.cfl=0.3"]
    expect:
      verdict: unstable
      diagnosis: ["energy balance error", "reduce cfl"]
      why: >-
        at the default cfl 0.3 the hourglass penalty (coefficient 10) is near its explicit limit: the energy error of the time integration grows to the 5 % bound at ~54000 steps

  # ---- near incompressibility, contact stiffness ----------------------------------------------
  # Reference: conservation of energy, bound 1 % (as every mechanics case; the 0.5 % of issue 7
  # is the drift of the 10^5-step run above).
  - name: poisson_0.49_vibration
    case: elastic_vibration.yaml
    set: ["materials[0].elastic.poisson_ratio=0.49", "time.max_steps=20000"]
    fast: true
    expect:
      verdict: stable
      reference: "energy conservation"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01
  - name: contact_very_soft
    case: contact_stiffness.yaml
    set: ["modules.mechanics.contact_penalty=0.01"]
    fast: true
    expect:
      verdict: stable
      reference: "energy conservation"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01
  - name: contact_very_stiff
    case: contact_stiffness.yaml
    set: ["modules.mechanics.contact_penalty=100"]
    fast: true
    expect:
      verdict: unstable
      diagnosis: ["energy balance error", "contact_penalty 100"]
      why: >-
        the penalty spring needs dt < 2 sqrt(m/k) = 0.2 s/c, the step is 0.36 s/c

  # ---- discretisation extremes ------------------------------------------------------------------
  # Reference: conservation of energy, bound 1 %. The single layer cannot form a 3D corrected
  # gradient and must be refused at set-up with the reason.
  - name: smoothing_1.0_spacings
    case: elastic_vibration.yaml
    set: ["bodies[0].smoothing_ratio=1.0", "time.max_steps=20000"]
    fast: true
    expect:
      verdict: stable
      reference: "energy conservation"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01
  - name: smoothing_3.0_spacings
    case: elastic_vibration.yaml
    set: ["bodies[0].smoothing_ratio=3.0", "time.max_steps=20000"]
    fast: true
    expect:
      verdict: stable
      reference: "energy conservation"
      error: "v('mechanics.energy_balance_error')"
      max_error: 0.01
      max_energy_error: 0.01
  - name: one_particle_thick_layer
    case: thin_layer.yaml
    fast: true
    expect:
      verdict: rejected
      diagnosis: ["correction matrix", "singular", "body 'layer'"]

# Shown under the report's table (what the runs say, read from report.csv; wall times are on a
# shared 2-core machine, one thread).
notes: |
  - **Stiff conduction.** At 1000x the explicit limit arkode-dirk is stable and within 0.073 %
    of the Fourier series (of the amplitude left; 0.025 % of the range), the issue's 1 %
    requirement. Every stable ARKODE integrator shows the same error: it is the spatial error
    of the 81 layers (forward Euler at its limit reads lower, 0.02 %: its time error cancels
    part of the space error). arkode-erk and forward Euler stay stable at any window because they
    sub-step (0.73 and 1.1 steps per explicit limit); forward Euler with one step per window
    (the paper's eq. 63 scheme) is stopped by the range guard in its first window at 10x,
    100x and 1000x with the hint to use arkode-dirk.
  - **integrator: auto.** It picks arkode-erk up to 300 limits per window: on this slab the
    explicit method is the faster one at 10x and 100x, and still in the single window of 1000x
    (wall times above), where the implicit one spends most of its steps on the start-up
    transient of the step initial condition. Over ten windows of 1000x DIRK takes 2.6 s and
    ERK 6.0 s, over ten of 300x 2.05 and 1.86 s (session 21, one core, medians of 3: `tlsph
    run cases/stability/copper_slab.yaml --set modules.thermal.integrator.type=arkode-dirk
    --set time.end=0.727`, and arkode-erk; `coupling.window` and `time.end` scaled for 300x),
    which puts the crossover near 350x (auto_thermal_integrator.cpp has the whole sweep).
  - **Stiff coupling.** The coupled compression with windows of up to ~100 thermal limits (the
    step ratio above is the largest of the windows sampled, the first and every 16th) is
    stable with arkode-dirk and arkode-erk, and both conserve heat to 1e-13 (arkode-erk
    did only to its tolerance, 7.8e-6 at rtol 1e-6, until it restarted every window in
    session 20: ERKStep had carried the old window's last right-hand side into the first
    stage of the next). Forward Euler with one step per window is stopped as
    soon as the window passes ~6 limits.
  - **Extreme impact.** The shipped Taylor case's cfl 0.5 is stable at 221 m/s but not at
    400 m/s (the energy guard stops it at 31 us, the impact face crushed to plastic strains
    above 20); at the default cfl 0.3 the 400 m/s impact runs with a 0.013 % energy balance.
    At 600 m/s cfl 0.3 is stopped too (34 us) and cfl 0.15 runs (balance 0.005 %): the stable
    cfl falls with the impact speed, which the step's sqrt(smallest stretch) factor does not
    capture. At 0.75 mm the 221 m/s rod is 4.1 % from the experiment (eq. 73).
  - **Long time.** 10^5 steps of the free elastic bar drift by 0.15 % at cfl 0.15 (the
    issue's 0.5 % requirement). At the default cfl 0.3 the same run gains energy until the
    guard stops it at ~53 000 steps (5 %): the whole imbalance is the integration defect
    (imbalance minus defect < 1e-14 of the input), i.e. the forces are consistent and the step
    is too large for the hourglass penalty (coefficient 10) over long times; without hourglass
    control cfl 0.3 stays within 0.42 %.
  - **Contact.** Penalty 0.01 bounces elastically; penalty 100 is stopped by the energy guard
    in the first contact steps, as the spring limit dt < 2 sqrt(m/k) predicts.
  - **Discretisation.** Smoothing 1.0 and 3.0 spacings run (balance 0.09 % and 0.57 %); a
    one-particle-thick layer is refused at set-up (singular correction matrix, exit 2).
  - **Guards not reached by the suite.** NaN/Inf, inverted particles and the collapsing step
    did not fire in any case: in every unstable run the energy or temperature guard stopped it
    first (they have their own unit tests).
