"""The multi-mode ROM and slow flow: K = 1 against the single-mode model, the linear spectrum
against the exact coupled frequencies, energy conservation, closed-form sine integrals, the
integrator's sparse kernel against a dense Lawson step."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import scipy.linalg
from scipy.integrate import solve_ivp

from vivgym.config import load_parameter_set, with_override
from vivgym.lines.config import load_line
from vivgym.lines.dampers import model_absorbers
from vivgym.lines.model import line_model
from vivgym.lines.modes import tension_parameter
from vivgym.lines.simulate import line_slow_flow
from vivgym.params import Absorber
from vivgym.physics import rom
from vivgym.physics import slowflow as sf
from vivgym.physics.basis import modal_basis
from vivgym.physics.modes import mode_shape, natural_frequencies, sine_mode
from vivgym.physics.multimode import equations as mm
from vivgym.physics.multimode.basis import multimode_basis, sine_integrals
from vivgym.physics.multimode.lawson import PER_COLUMN, SHARED, SINE, MultiModeLawson
from vivgym.physics.multimode.sine_wake import (
    sine_mode_numbers,
    sine_wake_sum,
    sine_wake_tables,
)
from vivgym.physics.multimode.slowflow import rhs_scratch, slow_flow_model, slow_rhs
from vivgym.physics.multimode.steady import _residual, _residual_jacobian, settle
from vivgym.resources import CONFIG_ROOT

PAPER_SETS = ("fig2", "fig7", "fig8", "fig10", "fig14")


def _paper(name: str):
    system = load_parameter_set(f"configs/paper/{name}.yaml").system
    if system.absorbers:
        system = with_override(system, "absorbers.gamma", "pi**4/2.5")
    basis = modal_basis(system)
    omega_s = system.shedding_frequency(basis.omega, 50.0)
    single = multimode_basis(system.cable.s, system.physical().absorbers, [system.mode])
    return system, basis, omega_s, mm.system_parameters(system, single, omega_s)


@pytest.mark.parametrize("name", PAPER_SETS)
def test_one_mode_is_the_single_mode_rom(name):
    system, basis, omega_s, params = _paper(name)
    p1 = rom.rom_parameters(system, basis, omega_s).vector
    n = system.n_absorbers
    x = np.random.default_rng(0).normal(size=(4 + 2 * n, 6)) * 0.1
    ref = rom.rhs(x, np.repeat(p1[:, None], 6, axis=1))
    got = mm.rhs(x, np.repeat(params.vector[:, None], 6, axis=1), 1, n)
    assert np.max(np.abs(got - ref)) <= 1e-12 * np.max(np.abs(ref))
    x0 = rom.LawsonBatch(p1).params[:1] * 0.0
    x0 = np.zeros((1, 4 + 2 * n))
    x0[0, 2] = 0.01
    _, a = rom.LawsonBatch(p1).advance(x0, 3000, stride=50)
    _, b = MultiModeLawson(params.vector, 1, n).advance(x0, 3000, stride=50)
    assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(a))


@pytest.mark.parametrize("name", PAPER_SETS)
def test_one_mode_is_the_single_mode_slow_flow(name):
    system, basis, omega_s, params = _paper(name)
    co = sf.slow_flow_coefficients(rom.rom_parameters(system, basis, omega_s), basis.omega)
    args = slow_flow_model(params, np.array([basis.omega])).arrays()
    rng = np.random.default_rng(1)
    for _ in range(5):
        z = rng.normal(size=4) * 0.05
        if not co.wake:
            z[2:] = [0.5 * co.q0, 0.0]
        ref = sf.rotating_rhs(z, co)
        da, db = np.empty(1, complex), np.empty(1, complex)
        slow_rhs(np.array([z[0] + 1j * z[1]]), np.array([z[2] + 1j * z[3]]), *args, da, db,
                 *rhs_scratch(1, args[10]))
        got = np.array([da[0].real, da[0].imag, db[0].real, db[0].imag])
        if not co.wake:
            got[2:] = 0.0
        assert np.max(np.abs(got - ref)) <= 1e-12 * np.max(np.abs(ref))


@pytest.mark.parametrize("s", [2.0, 2000.0, 2.0e4])
@pytest.mark.parametrize("modes", [[1, 2, 3], [97, 98, 99, 100, 101, 102, 103], [294, 300]])
def test_integrals_of_the_bare_cable_are_the_sine_closed_forms(s, modes):
    basis = multimode_basis(s, (), modes, integrals="quadrature")
    exact = sine_integrals(modes)
    for name, ref in exact.items():
        got = getattr(basis, name)
        assert np.max(np.abs(got - ref)) <= 1e-12 * np.max(np.abs(ref)), name
    n = np.array(modes, dtype=float)
    assert np.allclose(basis.omegas, n * np.pi * np.sqrt(n**2 * np.pi**2 + 2 * s * s),
                       rtol=1e-12, atol=0.0)
    fast = multimode_basis(s, (), modes)  # the closed forms themselves, and the same modes
    assert np.array_equal(fast.quartic, exact["quartic"])
    assert np.allclose(fast.omegas, basis.omegas, rtol=1e-12, atol=0.0)


@pytest.mark.parametrize("number", [1, 7, 226, 300])
def test_sine_mode_is_the_computed_mode_of_the_bare_cable(number):
    s = 5357.0
    exact = sine_mode(number, s)
    omega = natural_frequencies(s, (), number)[-1]
    assert exact.omega == pytest.approx(omega, rel=1e-12)
    computed = mode_shape(omega, s, ())
    xi = np.linspace(0.0, 1.0, 1001)
    for order in (0, 1, 2):
        scale = (number * np.pi) ** order
        assert np.max(np.abs(exact.derivative(xi, order) - computed.derivative(xi, order))
                      ) <= 1e-9 * scale


def test_sine_quartic_closed_form_against_quadrature():
    xi, w = np.polynomial.legendre.leggauss(400)
    xi, w = 0.5 * (xi + 1.0), 0.5 * w
    modes = [1, 2, 3, 5]
    y = np.sqrt(2.0) * np.sin(np.pi * np.outer(modes, xi))
    ref = np.einsum("an,bn,cn,dn,n->abcd", y, y, y, y, w)
    assert np.max(np.abs(sine_integrals(modes)["quartic"] - ref)) < 1e-13


def _drake_damper():
    line = load_line("configs/lines/drake_300m_damper.yaml")
    return tension_parameter(line), model_absorbers(line.dampers, line.span, line.mass,
                                                    line.ei)


def _structure(basis, absorbers, *, lam=0.0, gamma=None):
    n = len(absorbers)
    return mm.multimode_parameters(
        basis, s=basis.shapes[0].s, lam=lam, mu=0.0, f_L=0.0, alpha=0.0,
        omega_s=float(np.mean(basis.omegas)), G=0.0, C_L0=0.0, F=0.0, wake=False,
        alpha1=[a.alpha1 for a in absorbers], alpha2=[a.alpha2 for a in absorbers],
        k=[a.k for a in absorbers], gamma=[0.0] * n if gamma is None else gamma,
        c=[0.0] * n)


@pytest.mark.parametrize("modes", [[1, 2, 3], [95, 96, 97, 98, 99, 100, 101]])
def test_linear_spectrum_holds_every_exact_coupled_frequency(modes):
    s, absorbers = _drake_damper()
    basis = multimode_basis(s, absorbers, modes)
    K, n = len(modes), len(absorbers)
    matrix = mm.linear_matrix(_structure(basis, absorbers).vector, K, n)
    rows = [2 * i for i in range(K)] + [2 * i + 1 for i in range(K)] + list(
        range(4 * K, 4 * K + 2 * n))
    spectrum = np.abs(np.linalg.eigvals(matrix[np.ix_(rows, rows)]).imag)
    for omega in basis.omegas:
        assert np.min(np.abs(spectrum - omega)) <= 1e-9 * omega


def test_energy_is_conserved_without_dissipation_and_lift():
    absorbers = (Absorber(xi=0.13, alpha1=0.05, alpha2=0.1, k=400.0),
                 Absorber(xi=0.71, alpha1=0.0, alpha2=0.05, k=2000.0))
    basis = multimode_basis(3.0, absorbers, [1, 2, 3])
    params = _structure(basis, absorbers, lam=50.0, gamma=[300.0, 800.0])
    x0 = np.zeros((1, 4 * 3 + 4))
    x0[0, [0, 2, 4]] = [0.2, -0.1, 0.05]
    x0[0, 13] = 0.3
    vector = params.vector
    solution = solve_ivp(lambda t, x: mm.rhs(x, vector, 3, 2), (0.0, 2.0), x0[0],
                         method="DOP853", rtol=1e-12, atol=1e-14, t_eval=np.linspace(0, 2, 50))
    records = solution.y.T[None]
    e = mm.energy(records[0], params)
    e0 = mm.energy(x0[0], params)
    assert np.max(np.abs(e - e0)) <= 1e-9 * e0
    assert np.max(np.abs(records[0, :, 0])) > 0.05  # it moves


def test_time_unit_is_a_change_of_variables():
    """With ``τ' = τ/u`` velocities scale by ``u`` and ``ẋ`` rows: position rates by ``u``
    (they are velocities), accelerations by ``u²``."""
    _, _, _, params = _paper("fig8")
    u = 0.25
    scaled = params.in_time_unit(u)
    n = params.n_absorbers
    x = np.random.default_rng(2).normal(size=4 + 2 * n) * 0.1
    speeds = np.tile([1.0, u], 2 + n)
    f = mm.rhs(x, params.vector, 1, n)
    g = mm.rhs(x * speeds, scaled.vector, 1, n)
    assert np.allclose(g, f * speeds * u, rtol=1e-12, atol=0.0)


def _dense_lawson(vector, K, n, h, x0, steps):
    """Lawson-RK4 (``vivgym.physics.rom.lawson``'s scheme) in numpy: ``E`` from scipy's
    ``expm`` of the dense ``L``, the cubic terms as ``rhs − L x`` with every coefficient."""
    L = mm.linear_matrix(vector, K, n)
    E = scipy.linalg.expm(0.5 * h * L)

    def cubic(x):
        return mm.rhs(x, vector, K, n) - L @ x

    x, out = np.array(x0, dtype=float), []
    for _ in range(steps):
        a1 = cubic(x)
        ex = E @ x
        a2 = cubic(ex + 0.5 * h * (E @ a1))
        a3 = cubic(ex + 0.5 * h * a2)
        a4 = cubic(E @ (ex + h * a3))
        x = E @ (ex + h / 6.0 * (E @ a1 + 2.0 * a2 + 2.0 * a3)) + h / 6.0 * a4
        out.append(x)
    return np.array(out)


@pytest.mark.parametrize("numbers", [[97, 98, 99, 100, 101, 102, 103], [1, 2, 3, 5, 8, 13],
                                     [40], [2, 7, 9, 30], [5, 5, 6]])
def test_sine_wake_series_is_the_quartic_tensor(numbers):
    """The cosine series of ``Q²`` gives ``Σ_mjk W_imjk q_j q_k q̇_m`` of the closed-form
    tensor (the δ formula of :func:`sine_integrals`, itself checked against quadrature) to
    round-off, for consecutive high modes, for low ones where ``n_i = n_j + n_k + n_l``
    terms appear and for a repeated shape; and the check that a parameter vector is on this
    basis accepts the sine basis and rejects a changed tensor."""
    K = len(numbers)
    W = sine_integrals(numbers)["quartic"]
    rng = np.random.default_rng(K)
    x = rng.normal(size=(4 * K, 5))
    q, qd = x[2 * K::2], x[2 * K + 1::2]
    expected = np.einsum("imjk,jb,kb,mb->ib", W, q, q, qd)
    out = np.zeros_like(x)
    work = np.empty((mm.work_size(K), 5))
    sine_wake_sum(x, sine_wake_tables(np.array(numbers)), (), work, out, 5, K)
    assert np.allclose(out[2 * K + 1::2], expected, rtol=0, atol=1e-13 * np.abs(expected).max())
    assert np.abs(expected).max() > 0.01
    lay = mm.parameter_layout(K, 0)
    vector = np.zeros(lay["size"])
    vector[lay["slope"]:lay["slope"] + K * K] = np.diag((np.pi * np.array(numbers)) ** 2).ravel()
    vector[lay["wake"]:lay["absorbers"]] = mm.wake_block(np.eye(K), W)
    assert np.array_equal(sine_mode_numbers(vector, K, lay), numbers)
    vector[lay["wake"]] *= 1.0 + 1e-9
    assert sine_mode_numbers(vector, K, lay) is None


def _flows():
    """Slow flows of every kind: the bare span's (sine basis, cosine series), the damped
    span's (impedance form, dense tensor) and the paper's sets with cubic absorbers (modal
    form)."""
    out = []
    for name in ("drake_300m", "drake_300m_damper"):
        line = load_line(CONFIG_ROOT / "lines" / f"{name}.yaml")
        out.append(line_slow_flow(line_model(line, 3.0, 7, damping_ratio=2.5e-4)))
    for name in PAPER_SETS:
        _, basis, _, params = _paper(name)
        out.append(slow_flow_model(params, np.array([basis.omega])))
    return out


def test_newton_jacobian_is_the_residuals_derivative():
    """The exact Jacobian Newton uses (stretching, cubic absorbers, the wake by its tensor
    and by the series, the rotation and the pivot row) equals central differences of the
    residual, to 1e-7 of its largest entry."""
    rng = np.random.default_rng(11)
    for flow in _flows():
        d = 2 * flow.modes
        args = flow.arrays()
        assert flow.sine_numbers is not None or len(args[8]) > 0 or not flow.wake
        u = np.concatenate([0.05 * rng.normal(size=2 * d), [0.01]])
        pivot = 0
        exact = np.empty((2 * d + 1, 2 * d + 1))
        _residual_jacobian(u, args, pivot, exact)
        numeric = np.empty_like(exact)
        r1, r2 = np.empty(2 * d + 1), np.empty(2 * d + 1)
        for j in range(2 * d + 1):
            step = 1e-6
            up, down = u.copy(), u.copy()
            up[j] += step
            down[j] -= step
            _residual(up, args, pivot, r1)
            _residual(down, args, pivot, r2)
            numeric[:, j] = (r1 - r2) / (2 * step)
        assert np.max(np.abs(exact - numeric)) <= 1e-7 * np.max(np.abs(numeric)), flow.form
        assert np.max(np.abs(exact[:d, :d])) > 0.0


def test_slow_flow_wake_series_is_the_tensor_sum():
    """On a bare span's sine basis the slow flow sums its wake by the cosine series; its
    right-hand side equals the sum over the tensor's entries to round-off."""
    line = load_line(CONFIG_ROOT / "lines" / "drake_300m.yaml")
    model = line_model(line, 3.0, 7, damping_ratio=2.5e-4)
    flow = line_slow_flow(model)
    assert flow.sine_numbers is not None
    assert np.array_equal(flow.sine_numbers, model.basis.modes)
    tensor = dataclasses.replace(flow, sine_numbers=None)
    assert len(tensor.arrays()[8]) == 310 and len(flow.arrays()[8]) == 0
    rng = np.random.default_rng(5)
    z = rng.normal(size=14) + 1j * rng.normal(size=14)
    out = []
    for f in (flow, tensor):
        da, db = np.empty(7, dtype=complex), np.empty(7, dtype=complex)
        slow_rhs(z[:7], z[7:], *f.arrays(), da, db, *rhs_scratch(7, f.arrays()[10]))
        out.append(np.concatenate([da, db]))
    assert np.max(np.abs(out[0] - out[1])) <= 1e-13 * np.max(np.abs(out[1]))
    assert np.max(np.abs(out[1][7:])) > 0.1


def test_a_step_that_overflows_is_rejected_not_taken():
    """Dormand–Prince started with a step far past its stability limit (about 5 here)
    overflows to a NaN error estimate: the step is rejected and cut, so the end state is
    that of a sensible first step (before, the step was taken and the state came back NaN).
    A state that is not finite is handed back at once; a step that is not a positive
    number is an error, not an endless loop; a last step of a few rounding units is
    taken."""
    line = load_line(CONFIG_ROOT / "lines" / "drake_300m.yaml")
    flow = line_slow_flow(line_model(line, 3.0, 7, damping_ratio=1e-3))
    z0 = np.zeros(14, dtype=complex)
    z0[7:] = 0.05
    reference, _ = settle(flow, z0, 2000.0)
    assert 0.0 < np.max(np.abs(reference[:7])) < 1e-2
    for first_step in (50.0, 2000.0):
        z, step = settle(flow, z0, 2000.0, first_step)
        assert np.all(np.isfinite(z)) and 0.0 < step < 100.0
        assert np.max(np.abs(z - reference)) <= 1e-5 * np.max(np.abs(reference))  # rtol
    broken = z0.copy()
    broken[9] = np.nan
    z, _ = settle(flow, broken, 2000.0)
    assert np.isnan(z[9]) and np.array_equal(z[:9], broken[:9])
    for first_step in (0.0, -1.0, float("nan")):
        with pytest.raises(RuntimeError, match="not positive"):
            settle(flow, z0, 2000.0, first_step)
    # t + (duration − t) rounds below duration here: the old loop then took a last step of
    # one rounding unit (the floor of 1e-12 must not stop it)
    z, _ = settle(flow, z0, 0.057758932708421494, 0.0251477854957711)
    assert np.all(np.isfinite(z))


def test_chunk_width_gives_every_thread_a_chunk() -> None:
    """One column runs alone, small batches in chunks of 16, and chunks of 128 only once every
    thread has one (else 64, so that no thread idles)."""
    from vivgym.physics.multimode.lawson import _chunk_width

    assert _chunk_width(1, 2) == 1
    assert [_chunk_width(b, 2) for b in (2, 128)] == [16, 16]
    assert [_chunk_width(b, 2) for b in (129, 255, 256, 1000)] == [64, 64, 128, 128]
    assert [_chunk_width(b, 4) for b in (256, 511, 512)] == [64, 64, 128]


def test_chunks_in_threads_are_each_column_alone() -> None:
    """33 trajectories of the bare Drake band make three chunks of 16 columns, the last
    padded, run in threads: each column ends, and is recorded, exactly as in a batch of its
    own chunk's rows or of the padded chunk's two, and as with one thread; the caller's
    start is left as it was."""
    import numba

    params = line_model(load_line(CONFIG_ROOT / "lines" / "drake_300m.yaml"), 3.0, 7,
                        damping_ratio=2.5e-4).params
    K, n = params.modes, params.n_absorbers
    vectors = np.stack([params.in_time_unit(1.0 + 1e-3 * k).vector for k in range(33)])
    rng = np.random.default_rng(11)
    x0 = np.zeros((33, mm.state_size(K, n)))
    x0[:, 2 * K:4 * K:2] = 0.1 * rng.normal(size=(33, K))
    start = x0.copy()
    batch = MultiModeLawson(vectors, K, n)
    assert batch._width == 16 and batch.wake_form == SINE
    end, records = batch.advance(x0, 40, stride=8)
    assert np.array_equal(x0, start) and records.shape == (33, 5, x0.shape[1])
    assert np.max(np.abs(end - x0)) > 1e-3  # it moved
    for lo, hi in ((16, 32), (31, 33)):
        alone, alone_records = MultiModeLawson(vectors[lo:hi], K, n).advance(x0[lo:hi], 40,
                                                                              stride=8)
        assert np.array_equal(alone, end[lo:hi])
        assert np.array_equal(alone_records, records[lo:hi])
    threads = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        serial, serial_records = batch.advance(x0, 40, stride=8)
    finally:
        numba.set_num_threads(threads)
    assert np.array_equal(serial, end) and np.array_equal(serial_records, records)


@pytest.mark.parametrize("shared_wake", [True, False])
@pytest.mark.parametrize("name", ["drake_300m", "drake_300m_damper"])
def test_sparse_kernel_is_the_dense_lawson_step(name, shared_wake):
    """Seven modes near mode 97 at 3 m/s: without dampers the kernel skips the exact zeros of
    ``E`` and of the cubic coefficients and sums the wake over the sine basis's cosine series,
    with dampers nothing is zero; either way the trajectory is the dense computation's to
    round-off over 300 steps (15 periods), for a batch sharing one wake tensor and for one
    whose columns differ (then summed over the tensor per column)."""
    line = load_line(CONFIG_ROOT / "lines" / f"{name}.yaml")
    params = line_model(line, 3.0, 7, damping_ratio=2.5e-4).params
    K, n = params.modes, params.n_absorbers
    other = params if shared_wake else dataclasses.replace(params, quartic=1.5 * params.quartic)
    vectors = np.stack([params.vector, other.in_time_unit(1.01).vector])
    x0 = np.zeros((2, mm.state_size(K, n)))
    rng = np.random.default_rng(3)
    x0[:, 2 * K:4 * K:2] = 0.1 * rng.normal(size=(2, K))
    x0[:, 0:2 * K:2] = 1e-4 * rng.normal(size=(2, K))
    batch = MultiModeLawson(vectors, K, n)
    form = (PER_COLUMN if not shared_wake else SHARED if n else SINE)
    assert batch.sparse == (n == 0) and batch.wake_form == form
    if n == 0:  # the exact zeros are skipped: 310 of 1372 wake coefficients are kept
        assert batch._pattern[4].size < mm.dense_pattern(K, n)[4].size / 3
    reference = np.stack([_dense_lawson(vectors[c], K, n, batch.h[c], x0[c], 300)
                          for c in range(2)])
    scale = np.max(np.abs(reference), axis=1, keepdims=True)  # per trajectory and state row
    assert np.all(np.isfinite(reference)) and np.all(scale > 0.0)

    def error():
        return np.max(np.abs(batch.advance(x0, 300, stride=1)[1] - reference) / scale)

    assert error() <= 1e-12
    if form == SINE:  # the comparison sees one of the series' weights changed by 1e-6
        tables = list(batch._wake)
        tables[3] = tables[3].copy()
        tables[3][0, 1, 0] *= 1.0 + 1e-6
        batch._wake = tuple(tables)
        assert not error() <= 1e-9
        return
    # the comparison sees a single dropped coefficient (the error may even be NaN: without it
    # the wake can diverge)
    slope_at, slope_rows, stretch_at, stretch_rows, wake_at, wake_rows = batch._pattern
    dropped = wake_at.copy()
    dropped[0, 0] = len(params.vector)  # the zero row
    batch._pattern = (slope_at, slope_rows, stretch_at, stretch_rows, dropped, wake_rows)
    assert not error() <= 1e-9
