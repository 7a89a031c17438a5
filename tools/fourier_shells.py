"""Write liggghts_inputs/shells{2,3}d.in: the momentum Fourier modes of the Fourier shells in.hcs reduces.

The shells are the wave vectors k = 2 pi n / L with |n|^2 = 1 .. 4 (hcs_pipeline.fourier_shells.SHELLS
lists them).  For each mode the include file sums v_a cos(k.x) and v_a sin(k.x) over the particles
inside LIGGGHTS and, per shell, the squared moduli of the momentum amplitudes P_k = sum_i v_i exp(i k.x_i),
in all and along k (longitudinal).  Run ``python3 tools/fourier_shells.py`` after changing SHELLS;
tests/pipeline/rundata/test_fourier_shells.py checks that the committed files are what this script writes.
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow"))

from hcs_pipeline.rundata.fourier_shells import include_file  # noqa: E402

if __name__ == "__main__":
    for dim in (2, 3):
        (ROOT / "liggghts_inputs" / f"shells{dim}d.in").write_text(include_file(dim))
