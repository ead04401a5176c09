"""The matrix exponential of a whole stack of small matrices at once (Padé [13/13], scaling and squaring):
the pieces of the Floquet products (public name of a private module)."""

import math

import numpy as np

__all__ = ["expm_stack"]


#: Padé [13/13] coefficients and the 1-norm bound of scaling and squaring (Higham, SIAM J. Matrix Anal. Appl. 26
#: (2005) 1179-1193, Table 2.3 and Eq. 2.3).
_PADE13 = (64764752532480000.0, 32382376266240000.0, 7771770303897600.0, 1187353796428800.0, 129060195264000.0,
           10559470521600.0, 670442572800.0, 33522128640.0, 1323241920.0, 40840800.0, 960960.0, 16380.0, 182.0, 1.0)
_THETA13 = 5.371920351148152


def expm_stack(x):
    """exp of every matrix of a stack (K, n, n): Padé [13/13] with one scaling and squaring for the whole stack.

    ``scipy.linalg.expm`` loops over a stack in Python (~100 µs per small matrix); this is a handful of batched
    products and one batched solve. The scaling brings the largest 1-norm below θ13, where the [13/13] Padé
    approximant is accurate to the unit round-off (Higham 2005); smaller members are only more accurate.
    """
    norm = float(np.max(np.abs(x).sum(axis=-2))) if x.size else 0.0
    squarings = max(0, math.ceil(math.log2(norm / _THETA13))) if norm > _THETA13 else 0
    x = x / 2.0**squarings
    b = _PADE13
    eye = np.broadcast_to(np.eye(x.shape[-1]), x.shape)
    x2 = x @ x
    x4 = x2 @ x2
    x6 = x4 @ x2
    u = x @ (x6 @ (b[13] * x6 + b[11] * x4 + b[9] * x2) + b[7] * x6 + b[5] * x4 + b[3] * x2 + b[1] * eye)
    v = x6 @ (b[12] * x6 + b[10] * x4 + b[8] * x2) + b[6] * x6 + b[4] * x4 + b[2] * x2 + b[0] * eye
    r = np.linalg.solve(v - u, v + u)
    for _ in range(squarings):
        r = r @ r
    return r
