"""Rule collide_isolated_pairs: isolated collisions through the case's own in.hcs at its time step, at
temperatures spanning its run (engine.isolated_collisions): each pair's loss in the engine and as rebuilt
from its contact dumps, the data of the uncounted-loss prediction (beyond.csv)."""

import tempfile
from pathlib import Path

from hcs_pipeline.config.settings import setup_of
from hcs_pipeline.engine.isolated_collisions import isolated_collisions
from hcs_pipeline.engine.job import start
from hcs_pipeline.rundata.provenance import stamp
from hcs_pipeline.rundata.tables import case_origin, case_table

start(snakemake.log[0])
settings = snakemake.params.settings
output = Path(snakemake.output.table)
with tempfile.TemporaryDirectory(prefix="isolated_pairs_") as scratch:  # the engine's files: none is kept
    table = isolated_collisions(
        snakemake.input.deck[0], setup_of(settings), case_table(snakemake.input.reference, settings), scratch
    )
table.to_csv(output, index=False)
stamp(output, case_origin(settings, settings["case"]))
