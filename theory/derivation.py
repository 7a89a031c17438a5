r"""Re-derivation of the paper's coefficients from their defining integrals.

Nothing here uses a printed closed form.  The chain is

1. the basic integrals :math:`J_{k,l,m,n,p,\alpha}` of the Appendix
   (Eqs. ``eq:basin_App``, ``eq:bas_n0``-``eq:bas_n2``) in dimension ``d``;
2. the collision moments :math:`\mu_2, \mu_4` (Eq. ``mupa2``) and the
   Chapman-Enskog collision integrals :math:`\Omega_\eta, \Omega_\kappa`
   (Eqs. ``eq:def_Omegaeta_gen``, ``eq:def_Omegakap_gen``): each integrand is
   written in the centre-of-mass velocity :math:`\vec C`, the relative velocity
   :math:`\vec c_{12}` and the unit vector :math:`\vec e`, expanded in
   :math:`\delta'` and :math:`a_2` with the restitution law of Eq. ``epsc12``,
   and reduced to a sum of :math:`J` integrals;
3. the adiabatic :math:`a_2` from :math:`(d+2)\mu_2(1+a_2)-\mu_4=0`
   (Eq. ``eq:eqa2adiab`` in d dimensions);
4. the transport coefficients from the Chapman-Enskog moment equations solved
   order by order in :math:`\delta'` (Eqs. ``eqetavisco``, ``eqforkapvisco``
   and the equation for :math:`\mu`, derived in ``theory/ERRATA.md``,
   section "The equation for mu"), all in d dimensions;
5. the cooling time :math:`\tau_0` of the linear theory (Eq. ``tau0``).

Sympy keeps every step exact.  The restitution law is a parameter
(:class:`RestitutionLaw`), so another law of power-series form
:math:`\varepsilon = 1 + \sum_k b_k (\delta' |\vec c_{12}\cdot\vec e|^{\gamma})^k`
gives its own coefficients.

Weight of the J integrals: the paper prints :math:`\phi(c_{12})\phi(C)`, but
its closed forms (``eq:bas_n0``-``eq:bas_n2``) hold for the weight
:math:`\phi(c_1)\phi(c_2)=\pi^{-d}e^{-2C^2-c_{12}^2/2}` that the moments
actually carry (erratum E9); :func:`j_integral` uses that weight, and the
tests check it by quadrature and Monte Carlo.
"""

from dataclasses import dataclass
from functools import cache

import sympy as sp

__all__ = [
    "RestitutionLaw",
    "VISCOELASTIC",
    "ELASTIC",
    "j_integral",
    "derive",
    "derived_constants",
    "paper_form",
    "evaluate",
    "OMEGA0_SYMBOL",
    "OMEGA1_SYMBOL",
]

_R = sp.Rational

#: :math:`C_1` of Eq. ``eq:coeffepsC1`` as an exact sympy number.
C1_VALUE = sp.sqrt(sp.pi) / (2 ** _R(1, 5) * 5 ** _R(2, 5)) * sp.gamma(_R(3, 5)) / sp.gamma(_R(21, 10))
#: :math:`\omega_0` with the factor :math:`C_1` that Eq. ``eq:omegadef`` omits (erratum E1).
OMEGA0_VALUE = 2 * sp.sqrt(2 * sp.pi) * 2 ** _R(1, 10) * sp.gamma(_R(21, 10)) * C1_VALUE
#: :math:`\omega_1` of Eq. ``eq:omegadef``.
OMEGA1_VALUE = sp.sqrt(2 * sp.pi) * 2 ** _R(1, 5) * sp.gamma(_R(16, 5)) * C1_VALUE**2
#: Symbols in which :func:`paper_form` writes the results, as the paper does.
OMEGA0_SYMBOL, OMEGA1_SYMBOL = sp.symbols("omega0 omega1", positive=True)


@dataclass(frozen=True)
class RestitutionLaw:
    r"""A restitution law :math:`\varepsilon = 1 + \sum_{k\ge1} b_k x^k`, :math:`x = \delta' g^{\gamma}`.

    ``g`` is the normal impact speed in thermal units, :math:`|\vec c_{12}\cdot\vec e|`.

    Parameters
    ----------
    exponent : sympy.Rational
        :math:`\gamma` (1/5 for viscoelastic spheres, Eq. ``epsc12``).
    coefficients : tuple of sympy expressions
        :math:`(b_1, b_2, \dots)`; the derivation keeps orders up to 2.
    """

    exponent: sp.Rational
    coefficients: tuple

    def epsilon(self, x):
        return 1 + sum(b * x ** (k + 1) for k, b in enumerate(self.coefficients[:2]))


#: :math:`C_1` as a symbol: results for :data:`VISCOELASTIC` are expressed in
#: :math:`\omega_0 \propto C_1`, :math:`\omega_1 \propto C_1^2`, in which it cancels.
C1_SYMBOL = sp.Symbol("C1", positive=True)
#: Eq. ``epsc12``: :math:`\varepsilon = 1 - C_1 x + \frac35 C_1^2 x^2`, :math:`x=\delta'|\vec c_{12}\cdot\vec e|^{1/5}`.
VISCOELASTIC = RestitutionLaw(_R(1, 5), (-C1_SYMBOL, _R(3, 5) * C1_SYMBOL**2))
#: Elastic spheres, :math:`\varepsilon = 1`.
ELASTIC = RestitutionLaw(_R(1, 5), (0, 0))


# --------------------------------------------------------------------------
# 1. The basic integrals J (Appendix)
# --------------------------------------------------------------------------
def _beta(m, d):
    return sp.pi ** (sp.Rational(d - 1, 2)) * sp.gamma((m + 1) / sp.Integer(2)) / sp.gamma((m + d) / sp.Integer(2))


def _gamma(m, d):
    return 2 ** (-m / sp.Integer(2)) * sp.gamma((m + d) / sp.Integer(2)) / sp.gamma(sp.Rational(d, 2))


def _omega_d(d):
    return 2 * sp.pi ** sp.Rational(d, 2) / sp.gamma(sp.Rational(d, 2))


@cache
def j_integral(k, l, m, n, p, alpha, d):
    r"""Closed form of the basic integral :math:`J_{k,l,m,n,p,\alpha}` in dimension ``d``.

    .. math::
        J = \int d\vec c_{12}\, d\vec C\, d\vec e\; \Theta(-\vec c_{12}\cdot\vec e)
            |\vec c_{12}\cdot\vec e|^{1+\alpha}\, \phi(c_1)\phi(c_2)\,
            C^k c_{12}^l (\vec C\cdot\vec c_{12})^m (\vec C\cdot\vec e)^n (\vec c_{12}\cdot\vec e)^p

    Eqs. ``eq:bas_n0`` (n = 0), ``eq:bas_n1`` (n = 1), ``eq:bas_n2`` (n = 2),
    with the weight :math:`\phi(c_1)\phi(c_2)` (see the module docstring).

    Parameters
    ----------
    k, l, m, n, p : int
        Non-negative exponents, ``n`` in {0, 1, 2}.
    alpha : sympy.Rational
        Extra power of :math:`|\vec c_{12}\cdot\vec e|`.
    d : int
        Dimension (2 or 3).

    Returns
    -------
    sympy expression (exact).
    """
    alpha = sp.nsimplify(alpha)
    pre = 2 ** (l + m + p + alpha + 1) * _gamma(l + m + p + alpha + 1, d)
    if n == 0:
        return (
            (-1) ** p * (1 + (-1) ** m) * pre / _omega_d(d) * _beta(p + alpha + 1, d) * _beta(m, d) * _gamma(k + m, d)
        )
    if n == 1:
        return (
            (-1) ** (p + 1)
            * (1 + (-1) ** (m + 1))
            * pre
            / _omega_d(d)
            * _beta(p + alpha + 2, d)
            * _beta(m + 1, d)
            * _gamma(k + m + 1, d)
        )
    if n == 2:
        b1, b3 = _beta(p + alpha + 1, d), _beta(p + alpha + 3, d)
        return (
            (-1) ** p
            * (1 + (-1) ** m)
            * pre
            / ((d - 1) * _omega_d(d))
            * _gamma(k + m + 2, d)
            * ((d * b3 - b1) * _beta(m + 2, d) + (b1 - b3) * _beta(m, d))
        )
    raise ValueError(f"n must be 0, 1 or 2, got {n!r}")


# --------------------------------------------------------------------------
# 2. Integrands in terms of C, c12 and e
# --------------------------------------------------------------------------
CC, GG, CG, CE, GE, T_, DP, A2 = sp.symbols("CC gg Cg Ce ge t deltap a2")
_GRAM = {("C", "C"): CC, ("g", "g"): GG, ("e", "e"): sp.Integer(1), ("C", "g"): CG, ("C", "e"): CE, ("e", "g"): GE}


def _dot(u, v):
    """Scalar product of two vectors given as {basis: coefficient} over C, g (= c12), e."""
    return sp.expand(sum(cu * cv * _GRAM[tuple(sorted((bu, bv)))] for bu, cu in u.items() for bv, cv in v.items()))


def _velocities(law):
    r"""Pre- and post-collision velocities of Eq. ``1directcollviaCc``.

    ``t`` stands for :math:`|\vec c_{12}\cdot\vec e|^{\gamma}`; ``ge`` for
    :math:`\vec c_{12}\cdot\vec e` (negative for approaching particles).
    """
    h = (1 + law.epsilon(DP * T_)) / 2
    half = sp.Rational(1, 2)
    c1 = {"C": 1, "g": half}
    c2 = {"C": 1, "g": -half}
    c1p = {"C": 1, "g": half, "e": -h * GE}
    c2p = {"C": 1, "g": -half, "e": h * GE}
    return c1, c2, c1p, c2p


def _sonine2(x, d):
    """Second Sonine polynomial in d dimensions (S_2 of the paper for d = 3)."""
    return x**2 / 2 - sp.Rational(d + 2, 2) * x + sp.Rational(d * (d + 2), 8)


def _truncate(expr, max_dp, max_a2):
    poly = sp.Poly(sp.expand(expr), DP, A2)
    return sum(coeff * DP**i * A2**j for (i, j), coeff in poly.terms() if i <= max_dp and j <= max_a2)


#: Symbols for the reference integrals :math:`X_q = J_{0,0,0,0,2,q\gamma}` in d = 3.
#: Every J with the same q is a rational multiple of :math:`X_q` (the Gamma
#: functions differ by integer shifts), so results stay exact and short.
X = sp.symbols("X0 X1 X2", positive=True)


@cache
def _reference(q, exponent):
    return j_integral(0, 0, 0, 0, 2, q * exponent, 3)


@cache
def _ratio_to_reference(k, l, m, n, p, q, exponent, d):
    # a second pass applies the duplication formula that the first one sets up
    ratio = sp.gammasimp(sp.gammasimp(j_integral(k, l, m, n, p, q * exponent, d) / _reference(q, exponent)))
    if not ratio.is_Rational:
        raise ArithmeticError(f"J({k},{l},{m},{n},{p},{q}*{exponent}; d={d}) / X{q} = {ratio} is not rational")
    return ratio


def _integrate(expr, law, d):
    """Replace every monomial C^k c12^l (C.c12)^m (C.e)^n (c12.e)^p t^q by its J integral (in units of X_q)."""
    result = sp.Integer(0)
    poly = sp.Poly(sp.expand(expr), CC, GG, CG, CE, GE, T_)
    for (i, j, m, n, p, q), coeff in poly.terms():
        result += coeff * _ratio_to_reference(2 * i, 2 * j, m, n, p, q, law.exponent, d) * X[q]
    return sp.expand(result)


def _collect(expr):
    """{(order in delta', order in a2): coefficient} of a polynomial in delta' and a2."""
    poly = sp.Poly(sp.expand(expr), DP, A2)
    return {(i, j): c for (i, j), c in poly.terms()}


def _moment_integrand(power, law, d):
    r"""Integrand of :math:`\mu_p` (Eq. ``mupa2``) without the weight :math:`\Theta|c_{12}\cdot e|\phi\phi`."""
    c1, c2, c1p, c2p = _velocities(law)
    sq = [_dot(v, v) for v in (c1, c2, c1p, c2p)]
    k = power // 2
    delta = sq[2] ** k + sq[3] ** k - sq[0] ** k - sq[1] ** k
    s1, s2 = _sonine2(sq[0], d), _sonine2(sq[1], d)
    shape = 1 + A2 * (s1 + s2) + A2**2 * s1 * s2
    return -sp.Rational(1, 2) * _truncate(shape * _truncate(delta, 2, 0), 2, 2)


def _omega_eta_integrand(law, d):
    r"""Integrand of :math:`\Omega_\eta` (Eqs. ``eq:def_Omegaeta_gen``, ``eq:DijdelDij``) in d dimensions."""
    c1, c2, c1p, c2p = _velocities(law)
    sq = [_dot(v, v) for v in (c1, c2, c1p, c2p)]
    bracket = (
        _dot(c1p, c2) ** 2
        + _dot(c2p, c2) ** 2
        - _dot(c1, c2) ** 2
        - sq[1] ** 2
        - sq[1] / d * (sq[2] + sq[3] - sq[0] - sq[1])
    )
    return _truncate((1 + A2 * _sonine2(sq[0], d)) * _truncate(bracket, 2, 0), 2, 1)


def _omega_kappa_integrand(law, d):
    r"""Integrand of :math:`\Omega_\kappa` (Eqs. ``eq:def_Omegakap_gen``, ``eq:SdelS``) in d dimensions."""
    c1, c2, c1p, c2p = _velocities(law)
    sq = [_dot(v, v) for v in (c1, c2, c1p, c2p)]
    bracket = _dot(c1p, c2) * sq[2] + _dot(c2p, c2) * sq[3] - _dot(c1, c2) * sq[0] - sq[1] * sq[1]
    bracket = (sq[1] - sp.Rational(d + 2, 2)) * _truncate(bracket, 2, 0)
    return _truncate((1 + A2 * _sonine2(sq[0], d)) * bracket, 2, 1)


# --------------------------------------------------------------------------
# 3.-5. Adiabatic a2, Chapman-Enskog coefficients, tau0
# --------------------------------------------------------------------------
def _maxwell_average(poly_in_c2, d):
    r"""Average over the d-dimensional scaled Maxwellian of a polynomial in :math:`c^2`."""
    x = sp.Symbol("x")
    poly = sp.Poly(sp.expand(poly_in_c2(x)), x)
    return sum(coeff * sp.gamma(sp.Rational(d, 2) + k) / sp.gamma(sp.Rational(d, 2)) for (k,), coeff in poly.terms())


def _solve_orders(equation, unknowns):
    """Solve ``equation`` (a polynomial in delta') order by order for ``unknowns``."""
    eq = sp.expand(equation)
    conditions = [eq.coeff(DP, order) for order in range(1, len(unknowns) + 1)]
    solution = sp.solve(conditions, unknowns, dict=True)[0]
    return [sp.simplify(solution[u]) for u in unknowns]


def _moment_matrices(law, d):
    """(A, B) of Eq. eq:A: coefficients of delta'^k a2^n in mu2 and mu4."""
    mu2 = _collect(_integrate(_moment_integrand(2, law, d), law, d))
    mu4 = _collect(_integrate(_moment_integrand(4, law, d), law, d))
    return (
        [[sp.simplify(mu2.get((k, n), 0)) for n in range(3)] for k in range(3)],
        [[sp.simplify(mu4.get((k, n), 0)) for n in range(3)] for k in range(3)],
    )


def _moment(matrix, a2):
    return sum(matrix[k][n] * DP**k * a2**n for k in range(3) for n in range(3))


def _adiabatic_a2(A, B, d):
    """a21, a22 from (d+2) mu2 (1 + a2) - mu4 = 0 order by order in delta' (Eq. eq:eqa2adiab)."""
    a21, a22 = sp.symbols("a21 a22")
    a2 = a21 * DP + a22 * DP**2
    return _solve_orders((d + 2) * _moment(A, a2) * (1 + a2) - _moment(B, a2), [a21, a22])


def _omega_coefficients(integrand, prefix):
    """Omega = -(c0 + delta' c1 - delta'^2 c2) with c_i = c_i + c_i,a2 a2: the c's, and Omega's series."""
    omega = _collect(integrand)
    sign = {0: -1, 1: -1, 2: 1}
    coeffs = {
        f"{prefix}{i}{suffix}": sp.simplify(sign[i] * omega.get((i, j), 0))
        for i in range(3)
        for j, suffix in ((0, ""), (1, "_a2"))
    }
    return coeffs, omega


def _minus_series(omega, a2_series):
    """-Omega with a2 replaced by its adiabatic series, to second order in delta'."""
    return _truncate(sum(-c * DP**i * a2_series**j for (i, j), c in omega.items()), 2, 0)


@cache
def derive(dim=3, law=VISCOELASTIC):
    r"""Derive every coefficient of the paper for dimension ``dim`` and restitution ``law``.

    Returns
    -------
    dict
        Exact sympy expressions: ``A`` and ``B`` (3x3 nested lists, Eq. ``eq:A``),
        ``a21``, ``a22`` (Eq. ``a2adiab``), ``w`` and ``u`` (dicts with keys
        ``w0, w0_a2, w1, w1_a2, w2, w2_a2``, Eqs. ``eq:Omega_www``,
        ``eq:u0u1u2_kappa_vis``; :math:`w_i = w_i + w_{i,a2} a_2`), the elastic
        prefactors ``eta0_prefactor`` (:math:`\eta_0\sigma^{d-1}/\sqrt{mT}`) and
        ``kappa0_prefactor`` (:math:`\kappa_0\sigma^{d-1}\sqrt{m/T}`), the Table I
        coefficients ``eta1 ... zeta2``, ``omega2`` (:math:`\omega_2` in 3D,
        :math:`\tilde\omega_2` in 2D) and ``q0`` (from the linear-theory cooling time).
        The equations are written out in theory/ERRATA.md ("The Chapman-Enskog
        equations in d dimensions").
    """
    d = int(dim)
    # T d(delta')/dT = rate * delta', since delta' ~ v_T^exponent (Eq. eq:derdelprime: rate = 1/10)
    rate = law.exponent / 2
    A, B = _moment_matrices(law, d)
    a21, a22 = _adiabatic_a2(A, B, d)
    a2_series = a21 * DP + a22 * DP**2
    # Z = mu2 at the adiabatic a2: zeta0 = (2/d) v_T n sigma^(d-1) g2 Z
    Z = _truncate(_moment(A, a2_series), 2, 0)
    w, omega_eta = _omega_coefficients(_integrate(_omega_eta_integrand(law, d), law, d), "w")
    u, omega_kappa = _omega_coefficients(_integrate(_omega_kappa_integrand(law, d), law, d), "u")
    W, U = _minus_series(omega_eta, a2_series), _minus_series(omega_kappa, a2_series)
    W0, U0 = W.subs(DP, 0), U.subs(DP, 0)
    e1, e2, k1, k2, m1, m2 = sp.symbols("e1 e2 k1 k2 m1 m2")

    # viscosity: Z [E/2 + rate delta' E'] = 2d/((d-1)(d+2)) (W E - W0)
    E = 1 + e1 * DP + e2 * DP**2
    eta1, eta2 = _solve_orders(
        Z * (E / 2 + rate * DP * sp.diff(E, DP)) - sp.Rational(2 * d, (d - 1) * (d + 2)) * (W * E - W0), [e1, e2]
    )

    # thermal conductivity: 2ZK + rate delta' (ZK)' = 2/(d+2) K U - 8 U0/(d (d+2)^2) P
    K = 1 + k1 * DP + k2 * DP**2
    s_poly = lambda x: (x - sp.Rational(d + 2, 2)) ** 2 * x  # noqa: E731  (S^2 in thermal units)
    p_heat = (
        _maxwell_average(s_poly, d)
        + a2_series * _maxwell_average(lambda x: s_poly(x) * (_sonine2(x, d) + 1 - x), d)
        + rate
        * DP
        * sp.diff(a2_series, DP)
        * _maxwell_average(lambda x: (x - sp.Rational(d + 2, 2)) * x * _sonine2(x, d), d)
    )
    kappa1, kappa2 = _solve_orders(
        2 * Z * K
        + rate * DP * sp.diff(Z * K, DP)
        - sp.Rational(2, d + 2) * K * U
        + sp.Rational(8, d * (d + 2) ** 2) * U0 * p_heat,
        [k1, k2],
    )

    # mu: Z [(3/2) M + rate delta' M'] + Z K - 2/(d+2) U M = -2/(d+2) U0 a2
    K = 1 + kappa1 * DP + kappa2 * DP**2
    M = m1 * DP + m2 * DP**2
    mu1, mu2 = _solve_orders(
        Z * (sp.Rational(3, 2) * M + rate * DP * sp.diff(M, DP))
        + Z * K
        - sp.Rational(2, d + 2) * U * M
        + sp.Rational(2, d + 2) * U0 * a2_series,
        [m1, m2],
    )

    # zeta0 = (nT/eta0)(zeta1 delta' + zeta2 delta'^2) = (2/d) B Z
    zeta_factor = sp.Rational((d - 1) * (d + 2), 2 * d) / W0
    # tau0: at first order dT/dt = -(2/d) B T A10 delta' with delta' = delta (2T/T0)^rate, so
    # T/T0 = (1 + t/tau0)^(-1/(1/2 + rate)) with 1/tau0 = (1/2 + rate) (2/d) 2^rate A10 delta B(0).
    # The collision frequency is nu = Omega_d/sqrt(2 pi) B, and Eq. tau0 defines q0 by
    # tau_c(0)/tau0 = (16/5) q0 delta.
    tauc_over_tau0 = (
        (sp.Rational(1, 2) + rate) * sp.Rational(2, d) * 2**rate * A[1][0] * sp.sqrt(2 * sp.pi) / _omega_d(d)
    )
    return {
        "A": A,
        "B": B,
        "a21": a21,
        "a22": a22,
        "w": w,
        "u": u,
        # eta0 = (d-1)(d+2) T / (4 W0 v_T sigma^(d-1)); kappa0 = d (d+2)^2 v_T / (16 sigma^(d-1) U0)
        "eta0_prefactor": sp.simplify(sp.Rational((d - 1) * (d + 2), 4) / (W0 * sp.sqrt(2))),
        "kappa0_prefactor": sp.simplify(sp.Rational(d * (d + 2) ** 2, 16) * sp.sqrt(2) / U0),
        "eta1": eta1,
        "eta2": eta2,
        "kappa1": kappa1,
        "kappa2": kappa2,
        "mu1": mu1,
        "mu2": mu2,
        "zeta1": sp.simplify(zeta_factor * Z.coeff(DP, 1)),
        "zeta2": sp.simplify(zeta_factor * Z.coeff(DP, 2)),
        # zeta0 = (2/d) B (A10 delta' - omega2 delta'^2): omega2 (3D) and tilde-omega2 (2D) alike
        "omega2": sp.simplify(-Z.coeff(DP, 2)),
        "q0": sp.simplify(tauc_over_tau0 * sp.Rational(5, 16)),
    }


def _reference_values(exponent):
    return {X[q]: _reference(q, exponent) for q in range(3)}


def evaluate(expr, law=VISCOELASTIC):
    """Float value of a derived expression (nested lists and dicts are mapped)."""
    if isinstance(expr, dict):
        return {k: evaluate(v, law) for k, v in expr.items()}
    if isinstance(expr, (list, tuple)):
        return [evaluate(v, law) for v in expr]
    values = _reference_values(law.exponent)
    values[C1_SYMBOL] = C1_VALUE
    return float(sp.N(sp.sympify(expr).subs(values), 20))


def derived_constants():
    r"""Float values of :math:`C_1` (the input, Eq. ``epsc12``) and of :math:`\omega_0, \omega_1`, which the
    paper defines through the 3D moment :math:`\mu_2 = \omega_0\delta' - \omega_1\delta'^2 + \dots`
    (:math:`\mathcal A_{10}` and :math:`-\mathcal A_{20}` of Eq. ``eq:A``), derived from the integrals."""
    A = derive(3)["A"]
    return {"C1": evaluate(C1_SYMBOL), "omega0": evaluate(A[1][0]), "omega1": -evaluate(A[2][0])}


def paper_form(expr):
    r"""Rewrite a :data:`VISCOELASTIC` result in the paper's constants.

    Substitutes the reference integrals by :math:`\sqrt{2\pi}`, :math:`\omega_0`
    and :math:`\omega_1` (exact rational factors, found with ``gammasimp``) so
    that e.g. :math:`a_{21}` reads ``-3*sqrt(2)*omega0/(40*sqrt(pi))``.
    """
    if isinstance(expr, dict):
        return {k: paper_form(v) for k, v in expr.items()}
    if isinstance(expr, (list, tuple)):
        return [paper_form(v) for v in expr]
    ref = _reference_values(VISCOELASTIC.exponent)
    rho0 = sp.simplify(sp.gammasimp(sp.sqrt(2 * sp.pi) / ref[X[0]]))
    rho1 = sp.simplify(sp.gammasimp(OMEGA0_VALUE / (C1_VALUE * ref[X[1]])))
    rho2 = sp.simplify(sp.gammasimp(OMEGA1_VALUE / (C1_VALUE**2 * ref[X[2]])))
    sub = {
        X[0]: sp.sqrt(2 * sp.pi) / rho0,
        X[1]: OMEGA0_SYMBOL / (C1_SYMBOL * rho1),
        X[2]: OMEGA1_SYMBOL / (C1_SYMBOL**2 * rho2),
    }
    return sp.simplify(sp.expand(sp.sympify(expr).subs(sub)))
