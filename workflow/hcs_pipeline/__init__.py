"""Logic of the Snakemake workflow (imported by workflow/scripts, one thin script per rule).

Subpackages by responsibility, each importing only those below it (tests/pipeline/test_layers.py):

    report/     the HTML report: builder (tables and sentences from the analysis's tables), plots
    instability/ the instability study: the seeded shear mode's growth against linear hydrodynamics, its figure
    transport/  the transport study: decaying modes in the space DSMC (study), the DEM shear wave's fit
    analysis/   what the data say: timeseries (per run and seed mean), molecular_chaos (counted collisions
                against the Boltzmann equation), compare, attribution, beyond (part (iv)), extrapolation,
                claims, dsmc_reference
    engine/     the DEM engine (LIGGGHTS): running it safely (liggghts), its contact parameters, initial
                states, the cooling run (hcs_run) with checkpoints, interrupts and progress, the binary
                collision sweep (restitution_sweep), the shear-wave run
    rundata/    the files runs and rules write, read back verified: provenance (seals and stamps),
                moments, rebuilt_collisions, tables, columns, fourier_shells, homogeneity
    config/     the configuration: settings (a case's set-up), restitution, contact (time step), box,
                families, wave_box, and start-up: validation, checks, config_file, cost_model, preflight

theory/ (the installable package) is below all of them.
"""
