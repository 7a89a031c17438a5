"""The configuration: what a case is and whether a study may start.

settings      ConfigError, a case's set-up (CaseSetup) and the settings a rule depends on
restitution   how a case restitutes (viscoelastic or constant): the object the engine, DSMC and theory use
contact       the time step from the Hertz collision time, LIGGGHTS's Rayleigh guard, contact energies
box           the periodic box's edge, its cells and its critical size (linear stability)
families      the settings a family varies and their expansion into member cases
wave_box      the DEM shear wave's elongated box (transport.dem)
validation    the start-up checks' entry point (validate_config); checks holds the checks themselves
config_file   the YAML file as written (size, expressions, YAML 1.1 numbers, duplicate keys)
cost_model    memory and core-hours of a study; preflight: the machine just before the first job
"""
