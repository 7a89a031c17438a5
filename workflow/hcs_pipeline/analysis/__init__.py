"""What the data say, from verified tables.

timeseries       a run's T(t), a2, a3, contacts, flow and diagnostics; the seed mean with errors
molecular_chaos  counted collisions against the Boltzmann equation's, and the shares they make
dsmc_reference   the DSMC reference of a case (large N and the DEM's N)
compare          theory variants against DEM and DSMC, with verdicts
attribution      DEM - paper in four parts
beyond           part (iv), DEM - Boltzmann, in measured shares, and their hard-sphere, dilute limit
extrapolation    families fitted to the hard-sphere, dilute limit
claims           the paper's qualitative claims tested
"""
