"""Logic of the Snakemake workflow (imported by workflow/scripts)."""
