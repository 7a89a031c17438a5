"""Rule average_seeds: seed average and standard error of the mean per time point, from runs whose stamps
say they are this case's seeds, and no two alike."""

from hcs_pipeline.analysis.timeseries import ensemble
from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.provenance import refuse_identical, stamp
from hcs_pipeline.rundata.tables import case_origin, case_runs

start(snakemake.log[0])
settings = snakemake.params.settings
case = settings["case"]
paths = dict(zip(case["seeds"], snakemake.input, strict=True))
runs = case_runs(paths, settings, case)
refuse_identical({seed: digest for seed, (_, digest) in runs.items()})
ensemble([frame for frame, _ in runs.values()]).to_csv(snakemake.output.ensemble, index=False)
stamp(snakemake.output.ensemble, case_origin(settings, case))
