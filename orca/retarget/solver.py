"""Solvers for the bounded key-vector problem: our projected Levenberg-Marquardt, and scipy's for comparison.

``lm`` (the default) is a box-constrained Gauss-Newton/Levenberg-Marquardt on the objective's IRLS Hessian:
joints sitting on a limit with the gradient pushing outwards are frozen (active set), the others take the damped
Newton step, the result is clipped into the box, and the step is kept only if the cost went down (else the
damping grows and the step is re-solved from the same linearisation, at no FK cost).  Warm-started from the
previous frame it converges in 1-4 evaluations, each one FK + Jacobian.  ``lbfgsb`` and ``slsqp`` hand the same
cost and analytic gradient to scipy; ``benchmarks/bench_retarget.py`` measures all three, which is how ``lm``
was chosen (see docs/retarget.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np

SolverName = Literal["lm", "lbfgsb", "slsqp"]


class Objective(Protocol):
    def trial(self, x: np.ndarray) -> float:
        """Cost at ``x``."""
        ...

    def accept(self) -> tuple[np.ndarray, np.ndarray]:
        """Gradient and (approximate) Hessian at the last trial point."""
        ...

    def evaluate(self, x: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]: ...

    def start(self, x: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
        """:meth:`evaluate` at the warm start (may reuse kinematics from the previous frame)."""
        ...


@dataclass(frozen=True)
class SolveResult:
    x: np.ndarray
    cost: float
    iterations: int
    evaluations: int
    converged: bool


def solve_lm(
    obj: Objective,
    x0: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    max_iterations: int = 10,
    tolerance: float = 1e-3,
    damping: float = 0.1,
    ftol: float = 1e-3,
) -> SolveResult:
    """Minimise ``obj`` over the box ``[lower, upper]`` from ``x0`` (clipped into the box first).

    Stops when a step is shorter than ``tolerance`` (rad, Euclidean), when it lowers the cost by less than the
    fraction ``ftol``, or after ``max_iterations`` accepted steps.
    """
    x = np.minimum(np.maximum(x0, lower), upper)
    f, g, h = obj.start(x)
    evals = 1
    mu = damping
    tol2 = tolerance * tolerance
    converged = False
    it = 0
    for it in range(1, max_iterations + 1):
        at_lo, at_hi = x <= lower, x >= upper
        # (np.count_nonzero is ~5x cheaper than ndarray.any on a 16-vector; this loop is the hot path)
        free = ~((at_lo & (g > 0)) | (at_hi & (g < 0))) if np.count_nonzero(at_lo | at_hi) else None
        accepted = False
        for attempt in range(6):  # damping retries share one linearisation
            step = _damped_solve(h, g, mu) if free is None else _step(h, g, mu, free, at_lo, at_hi)
            xn = np.minimum(np.maximum(x + step, lower), upper)
            d = xn - x
            # Converged without paying for a trial: the first step of this linearisation is negligible (a held
            # pose, a converged frame).  Steps shrunk by the damping after a rejection do not count.  (Stopping
            # on a small *predicted* decrease instead was measured to strand poses against a joint limit.)
            if attempt == 0 and d @ d < tol2:
                converged = True
                break
            fn = obj.trial(xn)
            evals += 1
            if fn <= f:
                accepted = True
                break
            mu *= 8.0
        if converged:
            break
        if not accepted:
            converged = True  # no descent left at any damping: a (local) minimum within the box
            obj.trial(x)  # leave the objective at the returned point (the next frame's warm start)
            break
        decrease = f - fn
        x, f = xn, fn
        if decrease <= ftol * (f + decrease):
            converged = True
            break
        if it < max_iterations:
            g, h = obj.accept()
        mu = max(mu * 0.25, 1e-7)
    return SolveResult(x, f, it, evals, converged)


_DPOSV = None


def _spd_solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Solve ``a x = b`` for symmetric positive definite ``a`` (LAPACK dposv: a third of numpy.linalg.solve's
    per-call overhead at 16×16); falls back to a general solve if ``a`` is not positive definite."""
    global _DPOSV
    if _DPOSV is None:
        from scipy.linalg.lapack import dposv

        _DPOSV = dposv
    _, x, info = _DPOSV(a, b, overwrite_a=1, overwrite_b=0)
    if info != 0:  # pragma: no cover - the damped Gauss-Newton matrix is positive definite
        x = np.linalg.solve(a, b)
    return x


def _damped_solve(h: np.ndarray, g: np.ndarray, mu: float) -> np.ndarray:
    a = h.copy()
    n = a.shape[0]
    a.flat[:: n + 1] *= 1.0 + mu
    a.flat[:: n + 1] += 1e-12
    return _spd_solve(a, -g)


def _step(h, g, mu, free, at_lo, at_hi) -> np.ndarray:
    """Projected Newton step: joints on a limit that the gradient or the step pushes out stay put."""
    step = np.zeros_like(g)
    n = g.shape[0]
    for _ in range(3):
        if np.count_nonzero(free) == n:
            step = _damped_solve(h, g, mu)
        else:
            idx = np.flatnonzero(free)
            step[:] = 0.0
            if idx.size == 0:
                return step
            step[idx] = _damped_solve(h[idx][:, idx], g[idx], mu)
        out = free & ((at_lo & (step < 0)) | (at_hi & (step > 0)))
        if not np.count_nonzero(out):
            break
        free = free & ~out
    return step


def solve_scipy(
    obj: Objective,
    x0: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    method: Literal["lbfgsb", "slsqp"],
    max_iterations: int = 50,
    tolerance: float = 1e-4,
) -> SolveResult:
    """The same problem through ``scipy.optimize.minimize`` (L-BFGS-B or SLSQP) with the analytic gradient."""
    from scipy.optimize import Bounds, minimize

    cache: dict[bytes, tuple[float, np.ndarray]] = {}

    def fun(x: np.ndarray) -> tuple[float, np.ndarray]:
        key = x.tobytes()
        if key not in cache:
            c, g, _ = obj.evaluate(x)
            cache[key] = (c, g)
        return cache[key]

    res = minimize(
        fun,
        np.clip(x0, lower, upper),
        jac=True,
        method="L-BFGS-B" if method == "lbfgsb" else "SLSQP",
        bounds=Bounds(lower, upper),
        options={"maxiter": max_iterations, **({"ftol": tolerance**2} if method == "slsqp" else {})},
    )
    x = np.clip(res.x, lower, upper)
    return SolveResult(x, float(res.fun), int(res.nit), int(res.nfev), bool(res.success))


def solve(
    name: SolverName,
    obj: Objective,
    x0: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    max_iterations: int,
    tolerance: float,
    ftol: float = 1e-3,
) -> SolveResult:
    """Run solver ``name`` (``lm``, ``lbfgsb`` or ``slsqp``) on ``obj`` from ``x0`` within the box."""
    if name == "lm":
        return solve_lm(obj, x0, lower, upper, max_iterations, tolerance, ftol=ftol)
    if name in ("lbfgsb", "slsqp"):
        return solve_scipy(obj, x0, lower, upper, name, max(max_iterations, 50), tolerance)
    raise ValueError(f"unknown solver {name!r}: choose lm, lbfgsb or slsqp")
