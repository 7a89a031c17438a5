# DEM at the theory's limits: delta = 0.1 and 0.3, each run at three stiffnesses (Y = 1, 4, 16 GPa: a
# collision lasts 0.88, 0.50, 0.29 % of the mean free time at t = 0) and three packing fractions
# (0.025, 0.05, 0.1), one axis at a time around the base (1 GPa, 0.05), from the same seeds; T/T0 and
# a2 at 5, 10, 20 and 60 tau_c(0) extrapolated to the hard-sphere, dilute limit
# (results/hcs/extrapolation.csv and the report). At delta = 0.1 also N = 1000 and 8000 (the fit's
# 1/N axis), and a member at n_dt = 100 from the same states: the time step's effect, which the fit
# leaves out.
# snakemake --configfile config/limits.yaml  (runtime: see README)
material:
  youngs_modulus: 1.0e+9  # Pa
  poisson_ratio: 0.3
  density: 2500.0         # kg/m^3
  diameter: 1.0e-3        # m
initial_thermal_speed: 1.0
cases:
  - name: delta01
    delta: 0.1
    packing_fraction: 0.05
    particles: 2000
    seeds: [1, 2, 3, 4]
    t_max: 60
    family:
      youngs_modulus: [4.0e+9, 1.6e+10]
      packing_fraction: [0.025, 0.1]
      particles: [1000, 8000]
      steps_per_collision: [100]
  - name: delta03
    delta: 0.3
    packing_fraction: 0.05
    particles: 2000
    seeds: [1, 2, 3, 4]
    t_max: 60
    family: {youngs_modulus: [4.0e+9, 1.6e+10], packing_fraction: [0.025, 0.1]}
sampling_interval: 0.25
steps_per_collision: 50
