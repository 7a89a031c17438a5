$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the homogeneous-cooling study (config/config.yaml). SI units; times of the
  cooling runs in units of the initial mean collision time tau_c(0).
type: object
additionalProperties: false
required: [material, cases]
properties:
  material:
    type: object
    additionalProperties: false
    required: [youngs_modulus, poisson_ratio, density, diameter]
    properties:
      youngs_modulus: {type: number, minimum: 5.0e+6, maximum: 2.0e+12, description: "Young's modulus Y [Pa] (LIGGGHTS refuses below 5e6)"}
      poisson_ratio: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5}
      density: {type: number, minimum: 1.0, maximum: 30000, description: "[kg/m^3] (solid grains)"}
      diameter: {type: number, minimum: 1.0e-7, maximum: 1.0, description: "sigma [m]"}
  initial_thermal_speed:
    type: number
    exclusiveMinimum: 0
    maximum: 100
    default: 1.0
    description: "v_T(0) = sqrt(2 T0 / m) [m/s]"
  cases:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [name, packing_fraction, particles, seeds, t_max]
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_-]+$", maxLength: 64}
        delta: {type: number, minimum: 0, maximum: 0.6, description: "dissipative parameter delta of the paper; A follows"}
        A: {type: number, minimum: 0, maximum: 1.0, description: "dissipative constant A [s], instead of delta (delta <= 0.6)"}
        packing_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.3}
        particles: {type: integer, minimum: 2, maximum: 10000000}
        seeds:
          type: array
          minItems: 1
          maxItems: 64
          uniqueItems: true
          items: {type: integer, minimum: 0, maximum: 4294967295}
        t_max: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "run length [tau_c(0)]"}
        a2_initial: {type: number, minimum: -0.25, maximum: 0.6, default: 0.0}
        dimension:
          enum: [2, 3]
          default: 3
          description: "2: spheres confined to a plane (quasi-2D); packing_fraction is then the area fraction"
        restitution:
          enum: [viscoelastic, constant]
          description: "constant: the control gas, LIGGGHTS model hertz with coefficientRestitution (needs epsilon)"
        epsilon: {type: number, exclusiveMinimum: 0.05, maximum: 1, description: "constant restitution coefficient (LIGGGHTS: above 0.05; 1 does not cool)"}
        youngs_modulus: {type: number, minimum: 5.0e+6, maximum: 2.0e+12, description: "this case's Young's modulus [Pa] (default: material's)"}
        steps_per_collision: {type: number, minimum: 10, maximum: 10000, description: "this case's time steps per collision at g_max (default: steps_per_collision)"}
        engine: {enum: [liggghts, lammps], description: "this case's DEM engine (default: engine)"}
        family:
          type: object
          additionalProperties: false
          description: "run the case also at these settings, one at a time, and extrapolate DEM to the hard-sphere, dilute limit"
          anyOf: [{required: [youngs_modulus]}, {required: [packing_fraction]}, {required: [particles]}]
          properties:
            youngs_modulus:
              type: array
              minItems: 1
              maxItems: 6
              uniqueItems: true
              items: {type: number, minimum: 5.0e+6, maximum: 2.0e+12}
            packing_fraction:
              type: array
              minItems: 1
              maxItems: 6
              uniqueItems: true
              items: {type: number, exclusiveMinimum: 0, maximum: 0.3}
            particles:
              type: array
              minItems: 1
              maxItems: 6
              uniqueItems: true
              description: "finite-size members: the fit is linear in 1/N"
              items: {type: integer, minimum: 2, maximum: 10000000}
            steps_per_collision:
              type: array
              minItems: 1
              maxItems: 1
              description: "one other n_dt: a member that shows the time step converged (not a fit axis)"
              items: {type: number, minimum: 10, maximum: 10000}
      dependentRequired:
        epsilon: [restitution]
      if: {required: [restitution], properties: {restitution: {const: constant}}}
      then: {required: [epsilon]}
      oneOf:
        - required: [delta]
        - required: [A]
        - {required: [restitution, epsilon], properties: {restitution: {const: constant}}}
  sampling_interval: {type: number, exclusiveMinimum: 0, maximum: 1000, default: 0.25, description: "[tau_c(0)]"}
  steps_per_collision:
    type: number
    minimum: 10
    maximum: 10000
    default: 50
    description: "n_dt: dt = t_col(g_max)/n_dt; the material's Rayleigh guard may need more (checked)"
  adaptive_time_step:
    type: boolean
    default: true
    description: "re-choose dt before each sample from the fastest particle (in.hcs); false: dt of t = 0 throughout"
  g_max_over_thermal_speed:
    type: number
    minimum: 1
    maximum: 20
    default: 5.0
    description: "fastest normal impact the time step must resolve, in units of v_T(0)"
  engine:
    enum: [liggghts, lammps]
    default: liggghts
    description: "DEM engine of the cooling runs: LIGGGHTS 3.8 (pair gran hertz/stiffness) or LAMMPS (pair granular hertz/material, damping viscoelastic)"
  cross_check:
    oneOf:
      - {const: auto}
      - {type: array, maxItems: 64, uniqueItems: true, items: {type: string}}
    default: auto
    description: "cases also run in the other engine, from the same initial states, and compared pairwise (auto: the cases not run in LIGGGHTS)"
  mpi_ranks: {type: integer, minimum: 1, maximum: 1024, default: 1, description: "MPI ranks per engine run"}
  families: {type: object, description: "internal: filled in by the check from the cases' family (a user's own is refused)"}
  checkpoint_minutes: {type: number, exclusiveMinimum: 0, maximum: 1440, default: 5, description: "predicted LIGGGHTS run time between two checkpoints (restart files) of a cooling run [min]"}
  vtk_every: {type: integer, minimum: 0, maximum: 2147483647, default: 0, description: "VTK dump interval in steps (0: none)"}
  budget:
    type: object
    additionalProperties: false
    default: {}
    description: "refuse a case whose largest process needs more memory; warn above the core-hours"
    properties:
      memory_gb: {type: number, exclusiveMinimum: 0, default: 4.0}
      core_hours: {type: number, exclusiveMinimum: 0, default: 24.0}
  comparison:
    type: object
    additionalProperties: false
    default: {}
    properties:
      early_window: {type: number, exclusiveMinimum: 0, maximum: 10000, default: 5.0, description: "[0, early_window] tau_c(0)"}
      late_window_start: {type: number, exclusiveMinimum: 0, maximum: 10000, default: 20.0, description: "[tau_c(0)]"}
      cooling_window: {type: number, exclusiveMinimum: 0, maximum: 10000, default: 10.0, description: "length of each window of the cooling coefficient zeta eta0/(nT) from the counted collisions (results/hcs/zeta.csv) [tau_c(0)]"}
  dsmc:
    type: object
    additionalProperties: false
    default: {}
    description: "DSMC of the Boltzmann-Enskog equation per case (theory.dsmc), the exact kinetic reference"
    properties:
      particles: {type: integer, minimum: 1000, maximum: 10000000, default: 200000}
      seeds: {type: integer, minimum: 2, maximum: 64, default: 4}
  box_dsmc:
    type: object
    additionalProperties: false
    default: {}
    description: >
      DSMC of the Boltzmann equation in each case's own periodic box (theory.dsmc_box): the hydrodynamic
      fluctuations a Boltzmann gas has there, beside the DEM's and linear fluctuating hydrodynamics'
    properties:
      seeds: {type: integer, minimum: 2, maximum: 64, default: 12}
      particles_per_cell: {type: integer, minimum: 4, maximum: 1000, default: 4, description: "simulated particles per cell (N' = this x cells; the fluctuation energies scale to the DEM's N by N'/N)"}
      cells_per_mfp: {type: number, minimum: 0.5, maximum: 8, default: 1.5, description: "lambda / cell edge (the cells add (16/45 pi)(dx/lambda)^2 to the viscosity)"}
      step: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.05, description: "[tau_c(0)]"}
  binary_collisions:
    type: object
    additionalProperties: false
    default: {}
    properties:
      delta: {type: number, minimum: 0, maximum: 0.6, default: 0.2, description: "delta at v_T(0) of the tested contact"}
      speed_min: {type: number, exclusiveMinimum: 0, maximum: 100, default: 0.05, description: "[v_T(0)]"}
      speed_max: {type: number, exclusiveMinimum: 0, maximum: 100, default: 5.0, description: "[v_T(0)]"}
      speeds: {type: integer, minimum: 2, maximum: 100, default: 12}
      timestep_study:
        type: array
        maxItems: 10
        items: {type: number, minimum: 10, maximum: 10000}
        default: [25, 50, 100]
  instability:
    type: object
    additionalProperties: false
    required: [boxes]
    description: >
      The instability study (config/instability.yaml; absent: none): cubic periodic boxes just above the
      critical size L_c(0) of the shear mode, declared unstable on purpose, each seeded with the largest
      shear mode u_y = U v_T(0) sin(2 pi x / L) (in.shear_wave); its amplitude over the thermal speed
      grows while the box is unstable and decays once the viscoelastic gas's L_c(t) has outgrown L
      (hcs_pipeline.instability, theory.hydrodynamics)
    properties:
      packing_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.3, default: 0.1}
      seeds: {type: integer, minimum: 2, maximum: 256, default: 8, description: "independent runs per box (the error is their standard error)"}
      amplitude: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.25, description: "U [v_T(0)]"}
      boxes:
        type: array
        minItems: 1
        maxItems: 20
        items:
          type: object
          additionalProperties: false
          required: [name, size, t_max]
          properties:
            name: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_]{0,39}$"}
            size: {type: number, minimum: 0.5, maximum: 3, description: "L / L_c(0), L_c of the paper's coefficients (Table I; a constant epsilon: the first-Sonine eta(alpha) and Haff's cooling)"}
            t_max: {type: number, minimum: 15, maximum: 5000, description: "[tau_c(0)] (the growth is measured from 5 on, its peak through a running mean over 10)"}
            amplitude: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "U [v_T(0)] of this box (default: the study's; a box at a smaller U tests linearity)"}
            delta: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "delta at T0 (viscoelastic; the case's restitution otherwise)"}
            restitution: {enum: [viscoelastic, constant], default: viscoelastic}
            epsilon: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "the constant restitution (restitution: constant)"}
  transport:
    type: object
    additionalProperties: false
    required: [gases]
    description: >
      The transport study (config/transport.yaml; absent: none): decaying shear and heat modes in the
      space-resolved DSMC of the Boltzmann equation (theory.dsmc_space), in units of v_T(0), tau_c(0) and
      the mean free path lambda; dilute (g2 = 1), as Table I
    properties:
      dimension: {type: integer, enum: [2, 3], default: 3}
      particles: {type: integer, minimum: 20000, maximum: 20000000, default: 1000000, description: "simulated particles per run"}
      seeds: {type: integer, minimum: 2, maximum: 64, default: 8, description: "independent runs per mode, gas and k lambda"}
      amplitude: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.25, description: "U: shear flow [v_T(0)] or relative temperature amplitude; the shear mode is also run at U/2 (linearity)"}
      k_lambda:
        type: array
        minItems: 2
        maxItems: 8
        uniqueItems: true
        items: {type: number, minimum: 0.05, maximum: 1.0}
        default: [0.2, 0.3, 0.4]
        description: "wave numbers times lambda: the box is one wavelength; k lambda -> 0 by a line in (k lambda)^2"
      t_max: {type: number, minimum: 5, maximum: 2000, default: 30, description: "[tau_c(0)]"}
      start: {type: number, minimum: 0, maximum: 1000, default: 5, description: "first sample used [tau_c(0)]: the fluxes relax from the start's local equilibrium in a few tau_c"}
      window: {type: number, minimum: 0.5, maximum: 2000, default: 5, description: "length of each point along the cooling [tau_c(0)] (one window for an elastic gas)"}
      cells_per_mfp: {type: number, minimum: 1, maximum: 64, default: 8, description: "lambda / cell width (the cell-size error is (16/45 pi)/cells_per_mfp^2 of eta)"}
      step: {type: number, minimum: 0.001, maximum: 0.5, default: 0.1, description: "time step [tau_c(0)]"}
      polarization: {enum: [linear, circular], default: linear, description: "of the 3D gases' shear waves: circular adds u_z = U cos kx, a second measurement of eta in the same run with independent noise and a viscous heating uniform in x (a 2D gas has one transverse direction: linear)"}
      modes:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [shear, heat, density, cooling]}
        default: [shear, heat]
        description: "shear: eta; heat (a temperature wave at uniform pressure): kappa - mu n/T; density (a density wave at uniform T, with its sound waves): kappa and mu each; cooling (the homogeneous gas, theory.dsmc, each dissipative gas): zeta"
      gases:
        type: array
        minItems: 1
        maxItems: 10
        items:
          type: object
          additionalProperties: false
          required: [name, delta]
          properties:
            name: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_]{0,39}$"}
            delta: {type: number, minimum: 0, maximum: 0.5, description: "delta at T0 (0: elastic hard spheres; else the exact viscoelastic law)"}
            dimension: {type: integer, enum: [2, 3], description: "3: spheres, 2: disks (default: transport.dimension); one table and figure hold both"}
      dem:
        type: object
        additionalProperties: false
        required: [gases]
        description: >
          The shear wave in LIGGGHTS (workflow/hcs_pipeline/engine/shear_wave_run.py; absent: none): eta of the DEM gas
          from the decay of u_y = U sin(kx), the main configuration's material at packing_fraction in an
          elongated periodic box one wavelength long, against the DSMC at the same k lambda and Table I
        properties:
          gases:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_]{0,39}$"}
            description: "names of transport.gases (delta 0: elastic Hertz spheres, A = 0)"
          packing_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.3, default: 0.05}
          particles: {type: integer, minimum: 500, maximum: 10000000, default: 4000}
          seeds: {type: integer, minimum: 2, maximum: 256, default: 16, description: "independent runs per gas and k lambda (the error is their jackknife); half as many at U/2"}
          amplitude: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.25, description: "U [v_T(0)]; also run at U/2 at the smallest k lambda (linearity)"}
          k_lambda:
            type: array
            minItems: 1
            maxItems: 8
            uniqueItems: true
            items: {type: number, minimum: 0.05, maximum: 1.0}
            default: [0.3]
            description: "k lambda of the runs (lambda the Enskog gas's mean free path at T0); the DSMC's beside each that transport.k_lambda holds"
          t_max: {type: number, minimum: 2, maximum: 2000, default: 20, description: "[tau_c(0)] (the Enskog gas's)"}
          start: {type: number, minimum: 0, maximum: 1000, default: 5, description: "first sample fitted [tau_c(0)]: the stress builds from the start's local equilibrium"}
          window: {type: number, minimum: 1, maximum: 2000, default: 15, description: "length of each fitted window [tau_c(0)] (one window for an elastic gas)"}
