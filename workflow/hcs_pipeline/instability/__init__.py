"""The instability study (config key ``instability``): the seeded longest shear mode of boxes just above the
critical size, measured in LIGGGHTS (growth) against linear hydrodynamics (theory.hydrodynamics)."""
