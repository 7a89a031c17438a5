"""Rule extrapolate_family: one family's DEM values at fixed times, fitted against the soft contact and the
density and extrapolated to the hard-sphere, dilute limit (hcs_pipeline.extrapolation)."""

from hcs_pipeline.analysis.attribution import attribution_times
from hcs_pipeline.analysis.extrapolation import extrapolate, member_table
from hcs_pipeline.analysis.timeseries import ensemble
from hcs_pipeline.config.families import FIT_AXES
from hcs_pipeline.config.settings import setup_of, steps_per_collision
from hcs_pipeline.engine.job import start
from hcs_pipeline.report.plots import plot_extrapolation
from hcs_pipeline.rundata.homogeneity import homogeneous_until
from hcs_pipeline.rundata.provenance import stamp_made
from hcs_pipeline.rundata.tables import case_table, case_timeseries, write_table

start(snakemake.log[0])
settings = snakemake.params.settings  # {member: case_settings}, the base first
setups = {m: setup_of(s) for m, s in settings.items()}
runs, paths = {}, iter(snakemake.input.runs)
for m, s in settings.items():
    runs[m] = [case_timeseries(next(paths), s, s["case"], seed)[0] for seed in s["case"]["seeds"]]
n_dt = {m: steps_per_collision(s, s["case"]) for m, s in settings.items()}
members = [m for m in settings if n_dt[m] == n_dt[next(iter(settings))]]  # the fit's; the others: time step
timestep = next(((n_dt[m], runs[m]) for m in settings if m not in members), None)
values = {axis.fit_variable: [axis.value(setups[m]) for m in members] for axis in FIT_AXES}
axes = {name: v for name, v in values.items() if len(set(v)) > 1}  # the axes this family varies
t_max = min(float(r[0]["t_over_tauc0"].iloc[-1]) for r in runs.values())
times = attribution_times(t_max)  # the attribution splits (iv) at the same times
until = min(homogeneous_until(ensemble(runs[m]), setups[m].dimension) for m in settings)
boltzmann = case_table(snakemake.input.dsmc, next(iter(settings.values())))  # the base's
table = extrapolate(snakemake.wildcards.family, members, axes, runs, times, boltzmann, until, timestep)
write_table(table, snakemake.output.table, snakemake.input)
plot_extrapolation(table, member_table(members, values, runs, times), list(axes), snakemake.output.plot)
stamp_made(snakemake.output.plot, snakemake.input)
