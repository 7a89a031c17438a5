"""The DEM engine, LIGGGHTS: what writes its inputs, runs it and reads what it reduced.

liggghts            runs LIGGGHTS safely (validated -var arguments, log checks, timing)
liggghts_contact    the contact model's -var values (hertz/stiffness or the constant-restitution control)
initial_state       non-overlapping spheres at T0 (Maxwell or a requested a2) and their reduced sums
hcs_run             one homogeneous-cooling run in checkpointed segments (rule run_hcs)
checkpoint, interrupts, progress   a killed or stopped run continues; its progress in the rule's log
restitution_sweep   binary collisions against the exact epsilon(g) (rules sweep_restitution, ...)
shear_wave_run      the shear wave of the transport study in LIGGGHTS
"""
