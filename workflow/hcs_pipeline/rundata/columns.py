"""How the columns of the pipeline's tables are spelled: the one place writers and readers build names.

A quantity q (``T_over_T0``, ``a2``, ``a3``, or a share, ratio or part) is a column of its own; its
standard error over seeds is :func:`err` (q) = ``q_err``.  A quantity of one of several sources is
:func:`column` (q, source) = ``q_source``:

    timeseries.csv, ensemble.csv  q and err(q), per run or seed mean (run_data.TIMESERIES_COLUMNS)
    theory.csv                    column(q, v) for each theory variant v (theory.hcs.VARIANTS) and
                                  column(q, dsmc_variant(law)) with its err for the DSMC of each law
    comparison.csv                one row per case, variant and window (compare.compare)
    attribution.csv               column(q, part) and its err for each part of DEM - paper
    beyond.csv                    each share of (iv) (beyond.SHARES) and its err
    extrapolation.csv             one row per quantity and time: limit, limit_err, column("slope", axis)

:func:`variants_with_errors` reads back which variants of a table carry errors of their own (the
DSMC's), so no reader matches names by hand.
"""

__all__ = ["err", "column", "dsmc_variant", "variants_with_errors"]

_ERR = "_err"


def err(name):
    """The standard error's column of ``name``."""
    return f"{name}{_ERR}"


def column(quantity, source):
    """``quantity`` of one source: a theory variant, a DSMC law's variant, an attribution part, a fit axis."""
    return f"{quantity}_{source}"


def dsmc_variant(law):
    """The theory.csv variant of the DSMC of restitution law ``law`` (exact, series, constant)."""
    return f"dsmc_{law}"


def variants_with_errors(table, quantity="a2"):
    """The variants v of ``table`` (its column names) whose column(quantity, v) has an error column."""
    head = column(quantity, "")
    return sorted(
        name[len(head) : -len(_ERR)]
        for name in table
        if name.startswith(head) and name.endswith(_ERR) and name[len(head) : -len(_ERR)]
    )


#: Columns of :func:`chaos_ratios`.
RATIO_COLUMNS = ("rate_ratio", "g1_ratio", "g2_ratio", "g3_ratio", "loss_ratio", "impact_ratio", "realised_ratio")

#: The relative excesses of the DEM's dissipation over molecular chaos (see the module docstring).
DEFECTS = {
    "rate": "collision frequency over Enskog's",
    "impact": "impact speeds against molecular chaos",
    "realised": "energy per collision against isolated head-on collisions",
}

#: Columns :func:`run_diagnostics` adds to a run's timeseries: the ratios, molecular chaos's cooling
#: rate, and the shares of ln T (first order) of each defect, of the losses the counts miss, of the
#: flow and of the stored energy.
SHARE_COLUMNS = tuple(f"share_{d}" for d in DEFECTS) + ("share_uncounted", "share_flow", "share_stored")

#: ``share_realised`` split exactly into the share the contacts without a third sphere make (their loss
#: over head-on collisions', as if every contact were one of them: what isolated collisions predict) and
#: what the contacts that touched a third sphere change beyond it.
CONTACT_SPLIT_COLUMNS = ("share_two_body", "share_three_body")

DIAGNOSTIC_COLUMNS = RATIO_COLUMNS + ("zeta_chaos",) + SHARE_COLUMNS + CONTACT_SPLIT_COLUMNS + ("T_rebuilt_over_T0",)

#: The contact values of the pair correlation a run's snapshots give at each sample's end
#: (pair_distances.contact_values): of the approaching pairs (the collisions' g) and of the receding ones, and
#: the approaching pairs' contact values weighted by |g_n|^k (k = 1 .. 4, g_n in v_T(0)): contact_in_g1 is the
#: collision rate's, contact_in_g(k+1) / contact_in_g1 the collisions' <g^k>.
CONTACT_VALUE_COLUMNS = ("contact_in", "contact_out", *(f"contact_in_g{k}" for k in (1, 2, 3, 4)))

#: The shares a DSMC run can have: its collisions are binary and its gas has neither flow nor contacts.
DSMC_SHARE_COLUMNS = ("share_rate", "share_impact")
