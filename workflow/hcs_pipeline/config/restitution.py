"""How a case's particles restitute: the one object everything that depends on it derives from.

A case is viscoelastic (the paper's gas: the force law of theory.collision, epsilon falling with the impact
speed) or a control with a constant epsilon (``restitution: constant``).  From :class:`Restitution` come
LIGGGHTS's contact variables, the DSMC's laws, the restitution law the collision diagnostics compare with,
and which theory the case is held against.  The control's theory side uses the epsilon its LIGGGHTS contact
realises (binary.realised_epsilon, measured in binary collisions), passed as ``realised``.
"""

from dataclasses import dataclass

from theory.contact_lines import tsuji_argument
from theory.laws import ConstantLaw, ExactLaw

__all__ = ["Restitution", "VISCOELASTIC", "VISCOELASTIC_DSMC_LAWS"]

#: The DSMC laws of a viscoelastic case: the physical one and the paper's series for epsilon(g) (for the
#: attribution).
VISCOELASTIC_DSMC_LAWS = ("exact", "series")


@dataclass(frozen=True)
class Restitution:
    epsilon: float | None = None  # the control's constant epsilon; None: viscoelastic

    @classmethod
    def of_case(cls, case):
        """A case's restitution, from its keys ``restitution`` and ``epsilon``."""
        return cls(float(case["epsilon"])) if case.get("restitution") == "constant" else cls()

    @property
    def constant(self):
        return self.epsilon is not None

    @property
    def dsmc_laws(self):
        """The theory.laws names the DSMC runs the case with."""
        return ("constant",) if self.constant else VISCOELASTIC_DSMC_LAWS

    def engine_variables(self):
        """The -var values, in either engine, that select the contact model: contact_constant.in for the
        control (``epsilon`` for LIGGGHTS's, and the argument of LAMMPS's tsuji damping that gives LIGGGHTS's
        damping for LAMMPS's)."""
        if not self.constant:
            return {}
        return {"constant_restitution": 1, "epsilon": self.epsilon, "tsuji_epsilon": tsuji_argument(self.epsilon)}

    def law(self, realised=None):
        """The theory.laws law of the collisions: ExactLaw, or the control's ConstantLaw at the ``realised``
        epsilon when given (else at the one asked for)."""
        if not self.constant:
            return ExactLaw()
        return ConstantLaw(self.epsilon if realised is None else realised)


#: The paper's gas.
VISCOELASTIC = Restitution()
