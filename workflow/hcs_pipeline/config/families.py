"""The settings a family varies, one row each: everything the pipeline derives from an axis.

A family (analysis.extrapolation) runs its base case again with one setting changed at a time.  Adding an
axis means a row here, its values in the schema's ``family`` object (tests/pipeline/analysis/
test_extrapolation.py checks the two agree) and a test of its fit; the expansion (:func:`expand_families`),
the fit, the attribution, the plots and the report read it from this table.
"""

from collections.abc import Callable
from dataclasses import dataclass

__all__ = ["FamilyAxis", "FAMILY_AXES", "FIT_AXES", "axis_of"]


@dataclass(frozen=True)
class FamilyAxis:
    key: str  # the case key the family varies
    tag: str  # member names are <case>-<tag><i>
    # what the extrapolation fits against (linear in it to first order) and how a member's CaseSetup gives it;
    # None: not a fit axis (a time-step member is compared with the base instead, extrapolation.timestep_effect)
    fit_variable: str | None = None
    value: Callable | None = None
    label: str = ""  # the fit variable on a figure's axis
    part: str = ""  # attribution.csv's column stem of the share of (iv) along this axis
    meaning: str = ""  # of that share


FAMILY_AXES = (
    FamilyAxis(
        "youngs_modulus",
        "Y",
        "collision_to_free_time",
        lambda setup: setup.collision_to_free_time,
        "collision / free time (t = 0)",
        "beyond_stiffness",
        "the soft contact (collision time / free time)",
    ),
    FamilyAxis(
        "packing_fraction",
        "phi",
        "packing_fraction",
        lambda setup: setup.packing_fraction,
        "packing fraction",
        "beyond_density",
        "the density beyond Enskog",
    ),
    FamilyAxis(
        "particles",
        "N",
        "inverse_particles",
        lambda setup: 1 / setup.particles,
        "1 / N",
        "beyond_size",
        "the finite number of particles",
    ),
    FamilyAxis("steps_per_collision", "ndt"),
)
FIT_AXES = tuple(axis for axis in FAMILY_AXES if axis.fit_variable)


def axis_of(fit_variable):
    """The axis whose fit variable is ``fit_variable``."""
    return next(axis for axis in FIT_AXES if axis.fit_variable == fit_variable)


_TAGS = {axis.key: axis.tag for axis in FAMILY_AXES}


def member_name(case_name, key, index):
    return f"{case_name}-{_TAGS[key]}{index + 1}"


def expand_families(cases, base_youngs_modulus):
    """(cases, families): each case with a ``family`` replaced by its members, the case itself (the base
    member, keeping its name) and one member per listed value of each axis, the other settings unchanged
    (a star around the base: one axis varied at a time).  families: {case name: [member names]}."""
    expanded, families = [], {}
    for case in cases:
        family = case.get("family")
        if not family:
            expanded.append(case)
            continue
        base = {k: v for k, v in case.items() if k != "family"}
        base.setdefault("youngs_modulus", base_youngs_modulus)
        members = [base]
        for axis in FAMILY_AXES:
            for i, value in enumerate(family.get(axis.key, [])):
                members.append({**base, axis.key: value, "name": member_name(case["name"], axis.key, i)})
        expanded += members
        families[case["name"]] = [m["name"] for m in members]
    return expanded, families
