"""The DEM engines, LIGGGHTS (the default) and LAMMPS: what writes their inputs, runs them and reads what they reduced.

engines             what differs between the engines (inputs, executable, log, contact dump): the one seam
process             runs an engine safely (validated -var arguments, log checks, timing)
liggghts_contact    the contact model's -var values (the same numbers for both engines)
initial_state       non-overlapping spheres at T0 (Maxwell or a requested a2) and their reduced sums
hcs_run             one homogeneous-cooling run in checkpointed segments (rules run_hcs, run_twin)
checkpoint, interrupts, progress   a killed or stopped run continues; its progress in the rule's log
restitution_sweep   binary collisions against the exact epsilon(g), and the same ones in both engines
shear_wave_run      the shear wave of the transport and instability studies (LIGGGHTS)
"""
