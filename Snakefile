# Homogeneous cooling of viscoelastic spheres: LIGGGHTS against the kinetic theory.
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"


wildcard_constraints:
    case="|".join(CASES),
    seed=r"\d+",
    ndt=r"\d+(\.\d+)?",
    law="exact|series|constant",
    eps=r"\d+(\.\d+)?",
    dim="2|3",


include: "workflow/rules/contact.smk"
include: "workflow/rules/hcs.smk"
include: "workflow/rules/transport.smk"
include: "workflow/rules/instability.smk"
include: "workflow/rules/engines.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        all_outputs(),
    default_target: True
