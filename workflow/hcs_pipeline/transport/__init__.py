"""The transport study: Table I measured.

study            decaying shear, heat and density modes in the space DSMC; the coefficient table
shear_wave_fit   the DEM gas's viscosity from its shear wave's decay
"""
