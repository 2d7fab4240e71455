r"""Independent Rayleigh-Ritz reference for a tensioned pinned beam carrying point absorbers.

This module is deliberately self-contained (numpy and scipy only, nothing from ``vivgym``) so it
can serve as an independent check of the linear natural frequencies computed by the package.

Model (nondimensional)
----------------------
Beam displacement :math:`w(\xi, \tau)`, :math:`\xi \in [0, 1]`, simply supported
(:math:`w = w'' = 0` at both ends), governed by

.. math:: \ddot w + w'''' - 2 s^2 w'' = \text{(point forces)}.

Absorber :math:`p` sits at :math:`\xi_p \in (0, 1)` and consists of an in-span point mass
:math:`\alpha_{1p} \ge 0` on the beam and a suspended mass :math:`\alpha_{2p} > 0` (displacement
:math:`v_p`) attached through a linear spring :math:`k_p \ge 0`. The energies are

.. math::

    T &= \tfrac12 \int_0^1 \dot w^2 \, d\xi
         + \tfrac12 \sum_p \alpha_{1p} \dot w(\xi_p)^2
         + \tfrac12 \sum_p \alpha_{2p} \dot v_p^2, \\
    V &= \tfrac12 \int_0^1 \left(w''^2 + 2 s^2 w'^2\right) d\xi
         + \tfrac12 \sum_p k_p \left(w(\xi_p) - v_p\right)^2.

Without absorbers the natural frequencies are :math:`\omega_j = j\pi\sqrt{j^2\pi^2 + 2 s^2}`
with modes :math:`\sqrt2 \sin j\pi\xi`.

Discretisation
--------------
Rayleigh-Ritz with the bare-beam modes :math:`\phi_j(\xi) = \sqrt2 \sin(j\pi\xi)`,
:math:`j = 1, \dots, N` (``n_sine``) for the beam and the :math:`n` absorber coordinates
:math:`v_p`. With :math:`w = \sum_j a_j \phi_j` and :math:`\lambda_j = (j\pi)^4 + 2 s^2 (j\pi)^2`
the explicit dense, symmetric matrices on :math:`q = (a_1, \dots, a_N, v_1, \dots, v_n)` are

.. math::

    M &= \begin{pmatrix} I + \sum_p \alpha_{1p} \Phi_p \Phi_p^T & 0 \\
                         0 & \operatorname{diag}(\alpha_{2p}) \end{pmatrix}, \qquad
    K = \begin{pmatrix} \operatorname{diag}(\lambda_j) + \sum_p k_p \Phi_p \Phi_p^T
                         & -k_p \Phi_p \\
                         -k_p \Phi_p^T & \operatorname{diag}(k_p) \end{pmatrix},

with :math:`\Phi_p = (\phi_1(\xi_p), \dots, \phi_N(\xi_p))^T`. The Ritz values
:math:`\omega^2` solve :math:`K q = \omega^2 M q` and are upper bounds of the exact
:math:`\omega^2`, converging like :math:`N^{-3}` (the exact mode has a jump in :math:`w'''` at
each :math:`\xi_p`, so its sine coefficients decay like :math:`j^{-4}` and the neglected energy
like :math:`\sum_{j > N} j^{-4} \sim N^{-3}`).

Numerical note
--------------
A direct ``scipy.linalg.eigh(K, M)`` is *not* accurate here: :math:`\|K\| \approx (N\pi)^4
\approx 10^{14}` for :math:`N = 1000`, so a backward-stable dense solver has absolute errors
:math:`\sim \varepsilon \|K\|` in :math:`\omega^2`, i.e. relative errors up to :math:`10^{-4}`
in the fundamental (measured). We therefore still use a generic dense solver on the same two
matrices, but (i) solve the reciprocal pencil :math:`M q = \mu (K + \sigma M) q`,
:math:`\mu = 1/(\omega^2 + \sigma)`, whose *largest* eigenvalues are wanted and bounded by
:math:`1/\sigma`, after a symmetric Jacobi scaling of :math:`K + \sigma M` to unit diagonal, with
:math:`\sigma = \lambda_1` (positive, so that the zero-frequency modes of absorbers with
:math:`k_p = 0` are harmless); and (ii) polish each eigenvalue by the Rayleigh quotient
:math:`\omega^2 = V(q)/T(q)` of its computed eigenvector, evaluated from the energy expressions
above as sums of non-negative terms. This gives a round-off floor of about :math:`10^{-14}`
relative for the lowest ~20 modes, well below the truncation error.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import scipy.linalg as sla

__all__ = [
    "CONVERGENCE_ORDER",
    "DEFAULT_EXTRAPOLATION_SIZES",
    "DEFAULT_N_SINE",
    "assemble_matrices",
    "bare_frequencies",
    "extrapolated_frequencies",
    "observed_convergence_order",
    "rayleigh_ritz_frequencies",
]

#: Leading exponent :math:`q` of the truncation error :math:`\omega_N - \omega \sim C N^{-q}`.
CONVERGENCE_ORDER: int = 3
#: Default number of sine functions for a single Rayleigh-Ritz solve (~1 s, error <~ 1e-9).
DEFAULT_N_SINE: int = 2000
#: Default basis sizes for the extrapolation (multiples of 100, see
#: :func:`extrapolated_frequencies`).
DEFAULT_EXTRAPOLATION_SIZES: tuple[int, ...] = (1000, 1500, 2000)

Absorber = Mapping[str, float]


def _parse_absorbers(absorbers: Sequence[Absorber]) -> np.ndarray:
    r"""Validate absorber dictionaries and return an ``(n, 4)`` array ``[xi, alpha1, alpha2, k]``.

    Parameters
    ----------
    absorbers : sequence of mapping
        Each with keys ``xi`` (:math:`\xi_p \in (0, 1)`), ``alpha1`` (:math:`\alpha_{1p} \ge 0`),
        ``alpha2`` (:math:`\alpha_{2p} > 0`) and ``k`` (:math:`k_p \ge 0`).

    Returns
    -------
    numpy.ndarray
        Array of shape ``(n, 4)``.
    """
    rows = []
    for p, a in enumerate(absorbers):
        missing = {"xi", "alpha1", "alpha2", "k"} - set(a)
        if missing:
            raise KeyError(f"absorber {p} lacks keys {sorted(missing)}")
        xi, a1, a2, k = (float(a[key]) for key in ("xi", "alpha1", "alpha2", "k"))
        if not 0.0 < xi < 1.0:
            raise ValueError(f"absorber {p}: xi={xi} must lie in (0, 1)")
        if not (a1 >= 0.0 and a2 > 0.0 and k >= 0.0) or not np.isfinite([a1, a2, k]).all():
            raise ValueError(f"absorber {p}: need alpha1 >= 0, alpha2 > 0, k >= 0 (finite)")
        rows.append((xi, a1, a2, k))
    return np.array(rows, dtype=float).reshape(-1, 4)


def bare_frequencies(s: float, count: int) -> np.ndarray:
    r"""Natural frequencies of the bare tensioned pinned beam.

    Parameters
    ----------
    s : float
        Tension parameter :math:`s \ge 0`.
    count : int
        Number of modes.

    Returns
    -------
    numpy.ndarray
        :math:`\omega_j = j\pi\sqrt{j^2\pi^2 + 2 s^2}`, :math:`j = 1, \dots,` ``count``.
    """
    kj = np.pi * np.arange(1, count + 1)
    return kj * np.sqrt(kj**2 + 2.0 * float(s) ** 2)


def assemble_matrices(
    s: float, absorbers: Sequence[Absorber], n_sine: int
) -> tuple[np.ndarray, np.ndarray]:
    r"""Assemble the dense Rayleigh-Ritz stiffness and mass matrices.

    Parameters
    ----------
    s : float
        Tension parameter :math:`s`.
    absorbers : sequence of mapping
        Absorbers with keys ``xi, alpha1, alpha2, k``.
    n_sine : int
        Number :math:`N` of beam functions :math:`\phi_j = \sqrt2 \sin j\pi\xi`.

    Returns
    -------
    K, M : numpy.ndarray
        Symmetric :math:`(N + n) \times (N + n)` matrices on :math:`(a_1..a_N, v_1..v_n)`
        (see the module docstring); :math:`M` is positive definite, :math:`K` positive
        semi-definite (singular iff some :math:`k_p = 0`).
    """
    ab = _parse_absorbers(absorbers)
    n = int(n_sine)
    if n < 1:
        raise ValueError("n_sine must be >= 1")
    kj = np.pi * np.arange(1, n + 1)
    size = n + len(ab)
    K = np.zeros((size, size))
    M = np.zeros((size, size))
    beam = np.arange(n)
    K[beam, beam] = kj**4 + 2.0 * float(s) ** 2 * kj**2
    M[beam, beam] = 1.0
    for p, (xi, a1, a2, k) in enumerate(ab):
        phi = np.sqrt(2.0) * np.sin(kj * xi)
        M[:n, :n] += a1 * np.outer(phi, phi)
        K[:n, :n] += k * np.outer(phi, phi)
        K[:n, n + p] -= k * phi
        K[n + p, :n] -= k * phi
        K[n + p, n + p] += k
        M[n + p, n + p] += a2
    return K, M


def _energy_quotient(q: np.ndarray, s: float, ab: np.ndarray, n: int) -> np.ndarray:
    r"""Rayleigh quotient :math:`V(q)/T(q)` from the energy expressions, column by column.

    Parameters
    ----------
    q : numpy.ndarray
        Ritz vectors, shape ``(n + n_abs, m)``.
    s : float
        Tension parameter.
    ab : numpy.ndarray
        Parsed absorbers, shape ``(n_abs, 4)``.
    n : int
        Number of sine functions.

    Returns
    -------
    numpy.ndarray
        :math:`\omega^2` estimates, shape ``(m,)``.
    """
    kj = np.pi * np.arange(1, n + 1)
    a, v = q[:n], q[n:]
    lam = kj**4 + 2.0 * float(s) ** 2 * kj**2
    two_t = np.sum(a**2, axis=0)
    two_v = np.sum(lam[:, None] * a**2, axis=0)
    for p, (xi, a1, a2, k) in enumerate(ab):
        w_p = (np.sqrt(2.0) * np.sin(kj * xi)) @ a
        two_t += a1 * w_p**2 + a2 * v[p] ** 2
        two_v += k * (w_p - v[p]) ** 2
    return two_v / two_t


def rayleigh_ritz_frequencies(
    s: float,
    absorbers: Sequence[Absorber],
    count: int,
    n_sine: int = DEFAULT_N_SINE,
) -> np.ndarray:
    r"""Lowest positive Rayleigh-Ritz natural frequencies of the beam with point absorbers.

    Parameters
    ----------
    s : float
        Tension parameter :math:`s \ge 0` (bare :math:`\omega_j = j\pi\sqrt{j^2\pi^2+2s^2}`).
    absorbers : sequence of mapping
        Absorbers, each a mapping with keys ``xi`` (:math:`\xi_p`), ``alpha1``
        (:math:`\alpha_{1p}`), ``alpha2`` (:math:`\alpha_{2p}`) and ``k`` (:math:`k_p`).
        May be empty.
    count : int
        Number of frequencies to return.
    n_sine : int, optional
        Number :math:`N` of sine functions. The relative error (always positive: Ritz values are
        upper bounds) behaves like :math:`C N^{-3}`; measured for the lowest 20 modes it is
        1e-10 to 1e-9 at the default ``N = 2000`` (cost ~1 s) for the demo parameters
        (:math:`\alpha_{1p} = 0.01`), growing with the in-span masses (2e-8 for
        :math:`\alpha_{1p} = 0.5`, :math:`s = 50`). Prefer :func:`extrapolated_frequencies`.

    Returns
    -------
    numpy.ndarray
        The ``count`` lowest strictly positive :math:`\omega` (ascending). The exactly zero
        frequencies of absorbers with :math:`k_p = 0` (free suspended masses, one per such
        absorber) are dropped.

    Notes
    -----
    Matrices from :func:`assemble_matrices`; the eigenproblem is solved densely with
    :func:`scipy.linalg.eigh` using ``subset_by_index``, in the reciprocal, Jacobi-scaled
    form described in the module docstring, followed by a Rayleigh-quotient polish.
    """
    ab = _parse_absorbers(absorbers)
    n = int(n_sine)
    count = int(count)
    n_rigid = int(np.count_nonzero(ab[:, 3] == 0.0)) if len(ab) else 0
    size = n + len(ab)
    want = count + n_rigid
    if count < 1 or want > size:
        raise ValueError(f"count={count} must be in [1, {size - n_rigid}] for n_sine={n}")
    K, M = assemble_matrices(s, absorbers, n)
    sigma = float(bare_frequencies(s, 1)[0] ** 2)  # shift: lambda_1 of the bare beam
    A = K + sigma * M
    d = 1.0 / np.sqrt(np.diag(A))
    A *= d[:, None]
    A *= d[None, :]
    B = M * d[:, None]
    B *= d[None, :]
    _, x = sla.eigh(
        B,
        A,
        subset_by_index=[size - want, size - 1],
        overwrite_a=True,
        overwrite_b=True,
        check_finite=False,
    )
    omega2 = np.sort(_energy_quotient(d[:, None] * x, s, ab, n))
    if n_rigid:
        rigid, omega2 = omega2[:n_rigid], omega2[n_rigid:]
        if np.any(rigid > 1e-8 * sigma) or np.any(omega2 <= 1e-8 * np.max(rigid, initial=0.0)):
            raise RuntimeError("could not separate the zero-frequency modes of k_p = 0 absorbers")
    return np.sqrt(omega2)


def _richardson(values: np.ndarray, sizes: Sequence[int], orders: Sequence[int]) -> np.ndarray:
    r"""Fit :math:`f(N) = f_\infty + \sum_q c_q N^{-q}` exactly through the given sizes.

    Parameters
    ----------
    values : numpy.ndarray
        Shape ``(len(sizes), m)``.
    sizes : sequence of int
        Basis sizes :math:`N_i`.
    orders : sequence of int
        Exponents :math:`q`, ``len(sizes) - 1`` of them.

    Returns
    -------
    numpy.ndarray
        :math:`f_\infty`, shape ``(m,)``.
    """
    x = min(sizes) / np.asarray(sizes, dtype=float)  # scaled for conditioning
    design = np.column_stack([np.ones_like(x)] + [x**q for q in orders])
    return np.linalg.solve(design, values)[0]


def extrapolated_frequencies(
    s: float,
    absorbers: Sequence[Absorber],
    count: int,
    n_sine: Sequence[int] = DEFAULT_EXTRAPOLATION_SIZES,
    *,
    return_error: bool = False,
) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
    r"""Richardson-extrapolated (:math:`N \to \infty`) Rayleigh-Ritz natural frequencies.

    Parameters
    ----------
    s : float
        Tension parameter :math:`s \ge 0`.
    absorbers : sequence of mapping
        Absorbers with keys ``xi, alpha1, alpha2, k`` (see :func:`rayleigh_ritz_frequencies`).
    count : int
        Number of frequencies.
    n_sine : sequence of int, optional
        Two or more distinct basis sizes :math:`N_i`. The error model is
        :math:`\omega_N = \omega_\infty + c_3 N^{-3} + c_4 N^{-4} + \dots`, using the exponents
        :math:`3, 4, \dots` (``len(n_sine) - 1`` of them). The leading order 3 is verified
        empirically by :func:`observed_convergence_order`. Part of the :math:`N^{-4}` term
        oscillates like :math:`\cos(2\pi N \xi_p)`; with every :math:`N_i \xi_p` an integer
        (the default multiples of 100 for :math:`\xi_p` given to two decimals) it is a smooth
        power of :math:`N` and the 3-size fit removes it, otherwise it limits the accuracy to
        <= 2e-11 (measured with sizes ``(1001, 1499, 2003)``), still far below the raw error.
    return_error : bool, optional
        If true also return an error estimate: the change of the extrapolant when the
        highest-order term and the smallest size are dropped (for two sizes, the size of the
        correction :math:`|\omega_\infty - \omega_{N_{max}}|`, a conservative bound).

    Returns
    -------
    omega : numpy.ndarray
        Extrapolated lowest ``count`` positive frequencies, ascending.
    error : numpy.ndarray
        Absolute error estimate per mode (only if ``return_error``).

    Notes
    -----
    Against an independent high-precision solution (closed-form Green's function of the
    tensioned pinned beam, frequency determinant solved with 40 digits) the default sizes
    ``(1000, 1500, 2000)`` gave relative errors <= 7e-14 for the lowest 20 modes of all demo
    cases (s in {0, 2, 50}, absorbers at 0.1/0.9 or 0.37), <= 5e-15 for an irrational
    :math:`\xi_p`, and 1.2e-12 for three dissimilar absorbers with :math:`\alpha_{1p}` up to
    0.5 at :math:`s = 50`. Cost ~2-3 s on 2 cores.
    """
    sizes = sorted({int(n) for n in n_sine})
    if len(sizes) < 2:
        raise ValueError("need at least two distinct basis sizes")
    values = np.array([rayleigh_ritz_frequencies(s, absorbers, count, n) for n in sizes])
    orders = list(range(CONVERGENCE_ORDER, CONVERGENCE_ORDER + len(sizes) - 1))
    omega = _richardson(values, sizes, orders)
    if not return_error:
        return omega
    # two sizes: compare with the finest raw value; more: with the next-lower-order fit
    coarser = values[-1] if len(sizes) == 2 else _richardson(values[1:], sizes[1:], orders[:-1])
    return omega, np.abs(omega - coarser)


def observed_convergence_order(
    s: float,
    absorbers: Sequence[Absorber],
    count: int,
    n_sine: Sequence[int] = (500, 1000, 2000),
) -> np.ndarray:
    r"""Empirical convergence order :math:`q` of :math:`\omega_N` from three basis sizes.

    Parameters
    ----------
    s : float
        Tension parameter.
    absorbers : sequence of mapping
        Absorbers with keys ``xi, alpha1, alpha2, k``.
    count : int
        Number of modes.
    n_sine : sequence of int, optional
        Three sizes :math:`N_1 < N_2 < N_3` in geometric progression, ratio :math:`r`.

    Returns
    -------
    numpy.ndarray
        :math:`q_j = \log\left[(\omega_{N_1} - \omega_{N_2}) / (\omega_{N_2} -
        \omega_{N_3})\right] / \log r`; ``nan`` for modes whose differences are at round-off
        level (e.g. modes with a node at every :math:`\xi_p`, which are exact for any
        :math:`N`).
    """
    n1, n2, n3 = sorted(int(n) for n in n_sine)
    ratio = n2 / n1
    if not np.isclose(n3 / n2, ratio):
        raise ValueError("sizes must be in geometric progression")
    w1, w2, w3 = (rayleigh_ritz_frequencies(s, absorbers, count, n) for n in (n1, n2, n3))
    return _order_from_values(w1, w2, w3, ratio)


def _order_from_values(w1: np.ndarray, w2: np.ndarray, w3: np.ndarray, ratio: float) -> np.ndarray:
    """Convergence order from frequencies at three sizes in geometric progression.

    Parameters
    ----------
    w1, w2, w3 : numpy.ndarray
        Frequencies at :math:`N_1 < N_2 < N_3`, :math:`N_{i+1} / N_i = r`.
    ratio : float
        The ratio :math:`r`.

    Returns
    -------
    numpy.ndarray
        Orders, ``nan`` where a difference is below 1e-13 relative (round-off level).
    """
    d12, d23 = w1 - w2, w2 - w3
    noise = 1e-13 * w3
    with np.errstate(divide="ignore", invalid="ignore"):
        order = np.log(d12 / d23) / np.log(ratio)
    order[(np.abs(d12) < noise) | (np.abs(d23) < noise)] = np.nan
    return order


def _demo_cases() -> list[tuple[str, list[dict[str, float]]]]:
    """Absorber configurations used by the demo."""
    p4 = np.pi**4

    def absorber(xi: float, k: float) -> dict[str, float]:
        return {"xi": xi, "alpha1": 0.01, "alpha2": 0.2, "k": k}

    return [
        ("xi=0.1,0.9  k=pi^4/2.5", [absorber(0.1, p4 / 2.5), absorber(0.9, p4 / 2.5)]),
        ("xi=0.1,0.9  k=2pi^4", [absorber(0.1, 2 * p4), absorber(0.9, 2 * p4)]),
        ("xi=0.37     k=pi^4/2.5", [absorber(0.37, p4 / 2.5)]),
        ("xi=0.37     k=2pi^4", [absorber(0.37, 2 * p4)]),
    ]


def _max_rel(a: np.ndarray, b: np.ndarray) -> float:
    r"""Return :math:`\max_j |a_j / b_j - 1|`."""
    return float(np.max(np.abs(a / b - 1.0)))


def _sanity_checks() -> None:
    """Print physical limits the Ritz model must reproduce."""
    print("Sanity checks (relative deviations, n_sine=2000 unless noted, s=2, 10 modes)")
    for s in (0.0, 2.0, 50.0):
        err = _max_rel(rayleigh_ritz_frequencies(s, [], 20, 200), bare_frequencies(s, 20))
        print(f"  no absorbers, s={s:4}, n_sine=200: max|w/w_bare - 1| (20 modes) = {err:.1e}")
    s, m, xi = 2.0, 10, 0.37

    def one(alpha1: float, alpha2: float, k: float, count: int = m) -> np.ndarray:
        absorber = {"xi": xi, "alpha1": alpha1, "alpha2": alpha2, "k": k}
        return rayleigh_ritz_frequencies(s, [absorber], count)

    mass_only = one(0.01, 1.0, 0.0)  # k = 0: suspended mass decoupled, rigid mode dropped
    print(
        f"  k=0: independent of alpha2 (1 vs 1e3): {_max_rel(one(0.01, 1e3, 0.0), mass_only):.1e}"
    )
    for k in (1e-8, 1e-10):
        soft = one(0.01, 1e3, k, m + 1)
        print(
            f"  alpha2=1e3, k={k:.0e}: extra mode w/sqrt(k/alpha2) - 1 = "
            f"{soft[0] / np.sqrt(k / 1e3) - 1:.1e}, beam modes vs k=0 (mass alpha1 only): "
            f"{_max_rel(soft[1:], mass_only):.1e}  (both O(k))"
        )
    lumped = one(0.21, 1.0, 0.0)
    for k in (1e10, 1e11):
        print(
            f"  k={k:.0e} vs rigidly attached mass (alpha1+alpha2=0.21, k=0): "
            f"{_max_rel(one(0.01, 0.2, k), lumped):.1e}  (O(1/k))"
        )
    absorber = {"xi": 0.1, "alpha1": 0.01, "alpha2": 0.2, "k": 40.0}
    node = rayleigh_ritz_frequencies(s, [absorber], 12)
    print(
        "  absorber at xi=0.1 (node of mode 10): bare w_10 reproduced to "
        f"{np.min(np.abs(node / bare_frequencies(s, 10)[-1] - 1)):.1e}"
    )
    mirror = rayleigh_ritz_frequencies(s, [{**absorber, "xi": 0.9}], 12)
    print(f"  mirror symmetry xi=0.1 vs xi=0.9: {_max_rel(node, mirror):.1e}")
    print()


def _demo(count: int = 20) -> None:
    """Print extrapolated frequencies and convergence information for the demo cases."""
    import time

    _sanity_checks()
    sizes = DEFAULT_EXTRAPOLATION_SIZES
    print(f"Extrapolated frequencies w_inf, n_sine={sizes}, error model w_inf + c3/N^3 + c4/N^4")
    print("  d(N1,N2) = max_j |w_N1/w_N2 - 1|;  est = max_j (extrapolation error estimate)/w_j;")
    print("  observed order q = log2[(w_500 - w_1000)/(w_1000 - w_2000)]")
    for s in (0.0, 2.0, 50.0):
        for name, absorbers in _demo_cases():
            t0 = time.perf_counter()
            omega, err = extrapolated_frequencies(s, absorbers, count, sizes, return_error=True)
            elapsed = time.perf_counter() - t0
            raw = {n: rayleigh_ritz_frequencies(s, absorbers, count, n) for n in (500, *sizes)}
            order = _order_from_values(raw[500], raw[1000], raw[2000], 2.0)
            print(f"s={s:<4} {name}   (extrapolation {elapsed:.1f} s)")
            for row in range(0, count, 5):
                print("   " + "  ".join(f"{w:19.12f}" for w in omega[row : row + 5]))
            diffs = ", ".join(
                f"d({a},{b})={_max_rel(raw[a], raw[b]):.1e}"
                for a, b in zip((500, *sizes[:-1]), sizes, strict=True)
            )
            final = _max_rel(raw[sizes[-1]], omega)
            print(f"   {diffs}, |w_2000/w_inf - 1|<={final:.1e}, est={np.max(err / omega):.1e}")
            print(
                f"   observed order q: median {np.nanmedian(order):.3f}, range "
                f"[{np.nanmin(order):.3f}, {np.nanmax(order):.3f}] over "
                f"{np.count_nonzero(~np.isnan(order))} modes"
            )


if __name__ == "__main__":
    _demo()
