"""Is the gas still homogeneous?  The lowest Fourier modes (k = 2 pi / L along each axis) of the density
and of the transverse momentum, which the shear and clustering instabilities of a cooling granular gas
amplify first.

in.hcs reduces, every sample, shear_modes = sum over axes a and transverse components b of
|sum_i v_b,i exp(i k x_a,i)|^2 and density_modes = sum over a of |sum_i exp(i k x_a,i)|^2.  In a
homogeneous gas each complex shear amplitude has variance N T/m and each density amplitude at most N
(S(k) <= 1 for a dilute gas of hard spheres), so

    shear_signal = shear_modes / (d (d - 1) N T/m),   density_signal = density_modes / (d N)

are about 1, each the mean of d(d-1) (or d) exponential variables.  The thresholds are the values such a
mean exceeds with probability :data:`FALSE_ALARM` per sample: beyond them a mode has grown, i.e. the gas has
left the homogeneous state (a mean flow or clusters at the box scale).
"""

import math

import numpy as np

__all__ = ["FALSE_ALARM", "mode_sums", "signals", "limits", "homogeneous_until"]

#: Probability that a homogeneous gas crosses a threshold in one sample.
FALSE_ALARM = 1e-6


def _modes(dim):
    return dim * (dim - 1), dim  # complex shear amplitudes, density amplitudes


def limits(dim):
    """(shear, density) thresholds of the signals for a gas in ``dim`` dimensions."""
    from scipy.stats import gamma  # here: importing scipy.stats costs every Snakemake start-up half a second

    return tuple(float(gamma.isf(FALSE_ALARM, k) / k) for k in _modes(dim))


def mode_sums(positions, velocities, box):
    """shear_modes and density_modes as in.hcs reduces them, for positions and velocities (N, d)."""
    dim = positions.shape[1]
    phase = np.exp(2j * math.pi * positions / box)  # (N, d)
    density = float(np.sum(np.abs(phase.sum(axis=0)) ** 2))
    shear = sum(abs(np.sum(velocities[:, b] * phase[:, a])) ** 2 for a in range(dim) for b in range(dim) if a != b)
    return {"shear_modes": float(shear), "density_modes": density}


def signals(shear_modes, density_modes, sum_v2, particles, dim):
    """(shear_signal, density_signal): the mode sums over their values in a homogeneous gas."""
    n_shear, n_density = _modes(dim)
    T_over_m = sum_v2 / (particles * dim)
    return shear_modes / (n_shear * particles * T_over_m), density_modes / (n_density * particles)


def homogeneous_until(ensemble, dim):
    """The first time (t_over_tauc0) at which any seed's signal crossed its threshold, or inf."""
    shear_limit, density_limit = limits(dim)
    bad = (ensemble["shear_signal_max"] > shear_limit) | (ensemble["density_signal_max"] > density_limit)
    return float(ensemble["t_over_tauc0"][bad].iloc[0]) if bad.any() else math.inf
