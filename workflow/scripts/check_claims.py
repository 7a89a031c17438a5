"""Rule check_claims: the paper's qualitative HCS claims, each with its verdict from this run's data."""

import numpy as np
import pandas as pd

from hcs_pipeline.analysis.claims import evaluate_claims
from hcs_pipeline.config.settings import case_input, setup_of
from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.tables import case_table, read_table, write_table

start(snakemake.log[0])
inp = snakemake.input
cases = []
for name, settings in snakemake.params.cases.items():  # the viscoelastic cases
    setup = setup_of(settings)
    theory, dsmc = read_table(case_input(inp, "theory", name)), case_table(case_input(inp, "dsmc", name), settings)
    s = theory["t_over_tauc0"]
    on_grid = pd.DataFrame(
        {
            "t_over_tauc0": s,
            **{c: np.interp(s, dsmc["t_over_tauc0"], dsmc[c]) for c in ("T_over_T0", "T_over_T0_err", "a2", "a2_err")},
        }
    )
    cases.append(
        {"name": setup.name, "delta": setup.delta, "dimension": setup.dimension, "theory": theory, "dsmc": on_grid}
    )
params = snakemake.params
table = evaluate_claims(cases, read_table(inp.restitution), params.binary_delta, params.thermal_speed)
write_table(table, snakemake.output.table, inp)
