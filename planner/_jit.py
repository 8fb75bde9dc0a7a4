"""numba's njit when numba is installed (compiled, cached on disk), else identity."""
from __future__ import annotations

try:  # pragma: no cover - exercised implicitly
    import numba

    jit = numba.njit(cache=True, nogil=True)
    HAVE_NUMBA = True
except Exception:  # pragma: no cover
    def jit(f):
        return f

    HAVE_NUMBA = False
