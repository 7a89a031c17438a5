"""Rule extract_moments: T/T0, a2, a3, the contacts, the flow, the collisions of one run against molecular chaos
and its contact values (moments.txt, collisions.csv.gz and pair_distances.csv checked against the run's seal
and verified)."""

import json
from pathlib import Path

from hcs_pipeline.analysis.timeseries import timeseries
from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.engine.restitution_sweep import realised_epsilon
from hcs_pipeline.rundata.moments import read_moments
from hcs_pipeline.rundata.pair_distances import read_pair_distances
from hcs_pipeline.rundata.provenance import stamp, verify_run
from hcs_pipeline.rundata.rebuilt_collisions import read_collisions
from hcs_pipeline.rundata.tables import case_origin

start(snakemake.log[0])
settings = snakemake.params.settings
run_origin = case_origin(settings, settings["case"], int(snakemake.wildcards.seed))
verify_run(snakemake.input.stats, run_origin)
setup = setup_of(settings)
initial = json.loads(Path(snakemake.input.initial).read_text())
moments = read_moments(snakemake.input.moments, setup, initial)
collisions = read_collisions(snakemake.input.collisions, setup)
epsilon = realised_epsilon(snakemake.input.restitution[0]) if setup.restitution.constant else None
law = setup.restitution.law(epsilon)  # molecular chaos's, at what the engine's binary contacts realise
pairs = read_pair_distances(snakemake.input.pairs, setup.samples)
timeseries(moments, initial, setup, collisions, law, pairs).to_csv(snakemake.output.timeseries, index=False)
stamp(snakemake.output.timeseries, run_origin)
