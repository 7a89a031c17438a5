r"""The exact Boltzmann viscosity and heat conductivity of elastic hard spheres (3D) and disks (2D): the
Chapman-Enskog solution in Sonine polynomials, carried to the order at which it has converged.

The paper's :math:`\eta_0` and :math:`\kappa_0` (Eqs. ``etaelastic``, ``kapelastic``) are the first Sonine
approximation; the DSMC of the elastic gas measures the exact Boltzmann values, which lie above them.  Here
they are computed, not typed in: the ratio of the P-th Ritz (Sonine) approximation to the first,

.. math:: \frac{\eta_P}{\eta_1} = M_{00}\,(M^{-1})_{00}, \qquad
    M_{pq} = [\Phi_p, \Phi_q], \quad \Phi_p = (c_ic_j - \delta_{ij}c^2/d)\,L_p^{(d/2+1)}(c^2),

and for the conductivity the same with :math:`\Phi_p = c_i L_p^{(d/2)}(c^2)`, :math:`p \ge 1` (Chapman &
Cowling, 3rd ed., ch. 7 and sec. 10.21), :math:`c` in units of :math:`\sqrt{2T/m}` and :math:`L` the generalised
Laguerre (Sonine) polynomials.  The bracket integrals

.. math:: [F, G] = \int\!\!\int\!\!\int f_0 f_{0,1}\,\Delta F\cdot\Delta G\,(\mathbf g\cdot\hat n)\,
    d\hat n\,d\mathbf c\,d\mathbf c_1, \qquad \Delta F = F + F_1 - F' - F_1',

are evaluated exactly by quadrature: the integrand is a polynomial in the centre-of-mass velocity (Gauss-
Hermite), in :math:`g^2/2` (generalised Gauss-Laguerre) and smooth in the angle between :math:`\mathbf g` and
the apse line (Gauss-Legendre); the integrand's invariance under rotations and reflections fixes the
directions of :math:`\mathbf g` and of the apse line's plane.  The source terms are checked, not assumed, to
project on the first polynomial only.  Reference values: 1.016034 and 1.025218 for hard spheres (Pekeris &
Alterman, PNAS 43, 998 (1957)); about 1.022 and 1.029 for hard disks (Gass, J. Chem. Phys. 54, 1898 (1971)).
"""

from functools import cache

import numpy as np
import scipy  # its submodules load when first used: SciPy costs only the jobs that need it

from ._checks import dimension

__all__ = ["EXACT_ORDER", "sonine_ratio", "exact_elastic"]

#: The order at which :func:`exact_elastic` stops.  The Ritz values rise with the order towards the exact one,
#: their steps falling about threefold per order: from order 7 to 8 by 3e-7 (3D eta) to 3e-6 (2D kappa), so
#: order 8 is within about 2e-6 of the limit; in 3D it gives Pekeris & Alterman's six decimals
#: (tests/theory/test_chapman_enskog.py).
EXACT_ORDER = 8
_KINDS = ("eta", "kappa")
_ANGLES = 24  # Gauss-Legendre nodes of the apse angle: at order 8 the ratios agree with 32 nodes to 1e-12


def _sonine_functions(kind, c, order, dim):
    """Phi_p(c) for p of the basis (viscosity p = 0 .. order-1, conduction p = 1 .. order), as the
    independent components of the tensor or vector, the off-diagonal ones of a tensor counted twice (so that
    the dot product of two of them is the full contraction): shape (order, nodes, components)."""
    c2 = np.sum(c * c, axis=-1)
    if kind == "eta":
        parts = [c[..., i] * c[..., i] - c2 / dim for i in range(dim)]
        parts += [np.sqrt(2.0) * c[..., i] * c[..., j] for i in range(dim) for j in range(i + 1, dim)]
        tensor, alpha, degrees = np.stack(parts, axis=-1), dim / 2 + 1, range(order)
    else:
        tensor, alpha, degrees = c, dim / 2, range(1, order + 1)
    return np.stack([scipy.special.eval_genlaguerre(p, alpha, c2)[..., None] * tensor for p in degrees])


def _bracket_nodes(order, dim):
    """Nodes and weights of the bracket integral, up to a constant factor: the centre-of-mass velocity G
    (weight e^{-2G^2}), the relative speed g (weight g^d e^{-g^2/2}, along e_1) and the angle theta between
    g and the apse line n (weight cos theta sin^{d-2} theta), n in the (e_1, e_2) plane."""
    # the integrand is a polynomial of degree 4 order in G and of degree 2 order + 2 in u = g^2 / 2
    x, wx = scipy.special.roots_hermite(2 * order + 2)
    grids = np.meshgrid(*[x / np.sqrt(2.0)] * dim, indexing="ij")
    G = np.stack([grid.ravel() for grid in grids], axis=-1)
    wG = np.prod(np.meshgrid(*[wx] * dim, indexing="ij"), axis=0).ravel()
    u, wu = scipy.special.roots_genlaguerre(order + 4, (dim - 1) / 2)
    t, wt = np.polynomial.legendre.leggauss(_ANGLES)
    theta = np.pi / 4 * (t + 1)
    wtheta = np.pi / 4 * wt * np.cos(theta) * np.sin(theta) ** (dim - 2)
    return G, wG, np.sqrt(2 * u), wu, theta, wtheta


@cache
def _bracket_matrix(kind, order, dim):
    """M_pq = [Phi_p, Phi_q] and the source projections b_p = <Phi_p . Phi_source> (Maxwell average)."""
    G, wG, g, wg, theta, wtheta = _bracket_nodes(order, dim)
    M = np.zeros((order, order))
    e1, e2 = np.eye(dim)[0], np.eye(dim)[1]
    for gi, wgi in zip(g, wg, strict=True):
        for th, wth in zip(theta, wtheta, strict=True):
            rel = gi * e1
            n = np.cos(th) * e1 + np.sin(th) * e2
            after = rel - 2 * (rel @ n) * n
            delta = sum(
                sign * _sonine_functions(kind, G + half, order, dim)
                for sign, half in ((1, rel / 2), (1, -rel / 2), (-1, after / 2), (-1, -after / 2))
            )
            M += wgi * wth * np.einsum("pnk,qnk,n->pq", delta, delta, wG)
    # the source: c_i c_j - delta_ij c^2/d (viscosity), c_i (c^2 - (d+2)/2) = -c_i L_1^{(d/2)}(c^2) (conduction)
    r, wr = scipy.special.roots_genlaguerre(order + 4, dim / 2 - 1)  # c^2 = r with weight r^{d/2-1} e^{-r}, c along e_1
    c = np.sqrt(r)[:, None] * e1
    phi = _sonine_functions(kind, c, order, dim)
    b = np.einsum("pnk,nk,n->p", phi, phi[0], wr)  # the source is Phi_0 (viscosity), -Phi_1 (conduction)
    return M, b


def sonine_ratio(kind, dim=3, order=EXACT_ORDER):
    r"""The Boltzmann :math:`\eta` (``"eta"``) or :math:`\kappa` (``"kappa"``) of elastic hard d-spheres in the
    ``order``-th Sonine approximation, over the first (the paper's :math:`\eta_0`, :math:`\kappa_0`).

    Examples
    --------
    >>> round(sonine_ratio("eta", 3, order=1), 12)
    1.0
    """
    if kind not in _KINDS:
        raise ValueError(f"kind must be one of {_KINDS}, got {kind!r}")
    dim = dimension(dim)
    if not isinstance(order, int) or isinstance(order, bool) or order < 1:
        raise ValueError(f"order must be an integer >= 1, got {order!r}")
    M, b = _bracket_matrix(kind, order, dim)
    value = b @ np.linalg.solve(M, b)
    return float(value / (b[0] ** 2 / M[0, 0]))


def exact_elastic(kind, dim=3):
    r"""The exact Boltzmann :math:`\eta/\eta_0` or :math:`\kappa/\kappa_0` of elastic hard d-spheres
    (:func:`sonine_ratio` at :data:`EXACT_ORDER`), the limit a DSMC of the elastic gas must reach."""
    return sonine_ratio(kind, dim, EXACT_ORDER)
