"""Linearized implicit Euler and implicit Euler: single steps against hand solutions and their
defining equations, fixed particles, stability, energy decay, Newton failure, and the command."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from massspring.reference.cli import main
from massspring.reference.solution.drag_damping_force import DragDampingForce
from massspring.reference.solution.gravitational_force import GravitationalForce
from massspring.reference.implicit_euler import ImplicitEuler, NewtonDidNotConverge
from massspring.reference.linearized_implicit_euler import LinearizedImplicitEuler
from massspring.reference.scene import Scene
from massspring.reference.scene_file import SceneSpec
from massspring.reference.simple_gravity_force import SimpleGravityForce
from massspring.reference.simulation import make_integrator
from massspring.reference.solution.spring_force import SpringForce
from massspring.reference.solution.symplectic_euler import SymplecticEuler

from ._helpers import ASSETS, REPO

SETTINGS = settings(deadline=None, max_examples=25)
INTEGRATORS = [LinearizedImplicitEuler, ImplicitEuler]


def make_scene(x, v, masses, fixed, forces) -> Scene:
    spec = SceneSpec(path="<test>", mass=np.asarray(masses, dtype=float),
                     position=np.asarray(x, dtype=float).reshape(-1, 2),
                     velocity=np.asarray(v, dtype=float).reshape(-1, 2), fixed=np.asarray(fixed, dtype=bool))
    return Scene(spec, forces)


def force_at(scene, x, v) -> np.ndarray:
    """F = -gradU of the scene's forces at (x, v), computed from the forces directly."""
    grad = np.zeros(len(x))
    for force in scene.forces:
        force.add_gradient(x, v, scene.m, grad)
    return -grad


def implicit_residual(scene, x, v, v_new, h) -> float:
    """max |M (v' - v) - h F(x + h v', v')| over free entries, relative to the size of its terms."""
    free = ~np.repeat(scene.fixed, 2)
    F = force_at(scene, x + h * v_new * free, v_new)
    r = scene.m * (v_new - v) - h * F
    scale = max(1.0, np.abs(scene.m * v_new).max(), np.abs(scene.m * v).max(), np.abs(h * F).max())
    return float(np.abs(r[free]).max()) / scale


# One particle on the x axis tied to a fixed anchor at the origin, moving along the axis. There
# n = (1, 0) stays constant, so the spring (with damping), drag and gravity along x are linear:
# F = -k (x - l0) - (b + b_drag) v + m g. Implicit Euler v' = v + (h/m) F(x + h v', v') is then
# (m + h^2 k + h (b + b_drag)) v' = m v - h k (x - l0) + h m g, and linearized implicit Euler
# (M + h^2 k + h (b + b_drag)) dv = h F(x + h v, v) gives the same v' = v + dv.


def axis_scene(x1=1.7, v1=0.4, m=2.0, k=30.0, l0=1.2, b=0.3, drag=0.2, g=-1.5):
    forces = [SpringForce((1, 0), k, l0, b), DragDampingForce(drag), SimpleGravityForce(g, 0.0)]
    return make_scene([0, 0, x1, 0], [0, 0, v1, 0], [1.0, m], [True, False], forces)


@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("h", [0.01, 0.1, 1.0])
def test_step_on_the_axis_matches_the_hand_solution(integrator, h):
    x1, v1, m, k, l0, b, drag, g = 1.7, 0.4, 2.0, 30.0, 1.2, 0.3, 0.2, -1.5
    scene = axis_scene(x1, v1, m, k, l0, b, drag, g)
    integrator().step(scene, h)
    v_new = (m * v1 - h * k * (x1 - l0) + h * m * g) / (m + h * h * k + h * (b + drag))
    np.testing.assert_allclose(scene.v, [0, 0, v_new, 0], rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(scene.x, [0, 0, x1 + h * v_new, 0], rtol=1e-14, atol=1e-15)


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_energy_of_an_undamped_oscillator_shrinks_by_one_over_one_plus_h2_omega2(integrator):
    # With u = x - l0 and w = k/m, implicit Euler is u' = u + h v', v' = v - h w^2 u'. For
    # z = w u + i v this reads z = z' (1 + i h w), so |z'|^2 = |z|^2 / (1 + h^2 w^2), and the energy
    # E = m/2 (v^2 + w^2 u^2) = m/2 |z|^2 shrinks by exactly that factor every step.
    m, k, h = 2.0, 50.0, 0.05
    scene = make_scene([0, 0, 1.5, 0], [0, 0, 0.7, 0], [1.0, m], [True, False], [SpringForce((0, 1), k, 1.0)])
    step = integrator()
    ratio = 1.0 / (1.0 + h * h * k / m)
    energy = scene.energies()[2]
    for _ in range(40):
        step.step(scene, h)
        new_energy = scene.energies()[2]
        assert new_energy == pytest.approx(ratio * energy, rel=1e-12)
        energy = new_energy


def linear_scene(seed: int, n: int = 4) -> Scene:
    """Zero-rest-length springs (F = -k d, linear in x), drag, gravity: every force linear."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(-2, 2, 2 * n)
    v = rng.uniform(-1, 1, 2 * n)
    pairs = [(0, 1), (1, 2), (2, 3), (3, 0), (0, 2)]
    forces = [SpringForce(pairs, rng.uniform(1, 50, len(pairs)), 0.0), DragDampingForce(0.4),
              SimpleGravityForce(0.5, -9.81)]
    return make_scene(x, v, rng.uniform(0.5, 3, n), [True, False, False, False], forces)


@pytest.mark.parametrize("seed", range(5))
def test_for_linear_forces_implicit_euler_is_the_linearized_step(seed):
    # For F linear in (x, v), F(x + h v', v') = F(x + h v, v) + dF/dx h dv + dF/dv dv exactly, so the
    # linearized system at (x + h v, v) is the implicit equation itself: both give the same v', which
    # satisfies v' = v + h M^-1 F(x + h v', v'), and Newton needs one step (and one to confirm).
    h = 0.05
    linearized, implicit = linear_scene(seed), linear_scene(seed)
    x, v = linearized.x.copy(), linearized.v.copy()
    LinearizedImplicitEuler().step(linearized, h)
    newton = ImplicitEuler()
    newton.step(implicit, h)
    assert newton.iterations <= 2
    np.testing.assert_allclose(implicit.v, linearized.v, rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(implicit.x, linearized.x, rtol=1e-14, atol=1e-14)
    assert implicit_residual(linearized, x, v, linearized.v, h) < 1e-13


@st.composite
def nonlinear_scenes(draw):
    """Damped springs with rest lengths, gravitation, drag and gravity on 3-6 particles on a jittered grid."""
    n = draw(st.integers(3, 6))
    jitter = st.floats(-0.2, 0.2)
    grid = np.array([(p % 3, p // 3) for p in range(n)], dtype=float)
    x = (grid + np.array(draw(st.lists(st.tuples(jitter, jitter), min_size=n, max_size=n)))).ravel()
    v = np.array(draw(st.lists(st.floats(-2, 2), min_size=2 * n, max_size=2 * n)))
    masses = draw(st.lists(st.floats(0.5, 3), min_size=n, max_size=n))
    fixed = [draw(st.booleans()) if p == 0 else False for p in range(n)]
    pairs = [(p, p + 1) for p in range(n - 1)] + [(0, n - 1)]
    s = len(pairs)
    values = lambda low, high: np.array(draw(st.lists(st.floats(low, high), min_size=s, max_size=s)))  # noqa: E731
    forces = [SpringForce(pairs, values(1, 200), values(0.5, 1.5), values(0, 3)),
              GravitationalForce([(0, n - 1)], draw(st.floats(0.1, 2))),
              DragDampingForce(draw(st.floats(0, 1))), SimpleGravityForce(0.0, -9.81)]
    return make_scene(x, v, masses, fixed, forces), draw(st.sampled_from([0.005, 0.01, 0.03]))


@SETTINGS
@given(nonlinear_scenes())
def test_implicit_euler_solves_its_defining_equation(case):
    scene, h = case
    x, v = scene.x.copy(), scene.v.copy()
    ImplicitEuler().step(scene, h)
    assert implicit_residual(scene, x, v, scene.v, h) < 1e-14  # Newton stops at rounding level
    free = ~np.repeat(scene.fixed, 2)
    np.testing.assert_array_equal(scene.x, np.where(free, x + h * scene.v, x))


def finite_difference_matrix(scene, x, v, h) -> np.ndarray:
    """M - h^2 dF/dx - h dF/dv at (x, v) by central differences of the forces (independent of add_jacobian_*)."""
    n, eps = len(x), 1e-6
    dFdx, dFdv = np.empty((n, n)), np.empty((n, n))
    for c in range(n):
        e = np.zeros(n)
        e[c] = eps
        dFdx[:, c] = (force_at(scene, x + e, v) - force_at(scene, x - e, v)) / (2 * eps)
        dFdv[:, c] = (force_at(scene, x, v + e) - force_at(scene, x, v - e)) / (2 * eps)
    return np.diag(scene.m) - h * h * dFdx - h * dFdv


@SETTINGS
@given(nonlinear_scenes())
def test_linearized_step_solves_the_system_at_the_predicted_point(case):
    # FOSSSIM.md: (M - h^2 dF/dx(xp, v) - h dF/dv(xp, v)) dv = h F(xp, v) with xp = x + h v;
    # fixed rows and columns identity, right-hand side 0. Built here from finite differences.
    scene, h = case
    x, v = scene.x.copy(), scene.v.copy()
    free = ~np.repeat(scene.fixed, 2)
    xp = x + h * v * free
    A = finite_difference_matrix(scene, xp, v, h)
    rhs = h * force_at(scene, xp, v)
    A[~free, :] = 0
    A[:, ~free] = 0
    A[~free, ~free] = 1
    rhs[~free] = 0
    expected_v = v + np.linalg.solve(A, rhs)
    LinearizedImplicitEuler().step(scene, h)
    np.testing.assert_allclose(scene.v, expected_v, rtol=1e-6, atol=1e-7)
    np.testing.assert_array_equal(scene.x, np.where(free, x + h * scene.v, x))


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_fixed_particles_stay_put(integrator):
    # Particle 0 is fixed (and even carries a velocity); springs and gravitation pull on it.
    forces = [SpringForce([(0, 1), (1, 2), (0, 2)], 80.0, 0.8, 0.5), GravitationalForce((0, 2), 1.0),
              SimpleGravityForce(0, -9.81), DragDampingForce(0.1)]
    scene = make_scene([0, 0, 1, 0.1, 0.4, -0.9], [0.5, -0.25, 0, 1, -1, 0], [1, 2, 1.5], [True, False, False], forces)
    x0, v0 = scene.x[:2].copy(), scene.v[:2].copy()
    step = integrator()
    for _ in range(50):
        step.step(scene, 0.02)
    np.testing.assert_array_equal(scene.x[:2], x0)
    np.testing.assert_array_equal(scene.v[:2], v0)
    assert not np.allclose(scene.x[2:], [1, 0.1, 0.4, -0.9])  # the others did move


def stiff_scene() -> Scene:
    # k / m = 1e6: h w = 10 at h = 0.01, far beyond symplectic Euler's stability limit h w < 2.
    return make_scene([0, 0, 1.1, 0.05], [0, 0, 0, 0], [1, 1], [True, False], [SpringForce((0, 1), 1e6, 1.0)])


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_implicit_integrators_are_stable_on_a_stiff_spring_where_symplectic_euler_is_not(integrator):
    h = 0.01
    explicit, implicit = stiff_scene(), stiff_scene()
    start = implicit.energies()[2]
    with np.errstate(all="ignore"):
        for _ in range(100):
            SymplecticEuler().step(explicit, h)
    assert not np.isfinite(explicit.x).all() or np.abs(explicit.x).max() > 1e6
    step = integrator()
    for _ in range(100):
        step.step(implicit, h)
    assert np.isfinite(implicit.x).all()
    assert implicit.energies()[2] <= start
    assert np.hypot(*implicit.x[2:]) == pytest.approx(1.0, abs=0.05)  # near rest length


def test_newton_that_does_not_converge_raises_and_leaves_the_state_alone():
    scene = make_scene([0, 0, 1.6, 0.3], [0, 0, 1, -2], [1, 1], [True, False], [SpringForce((0, 1), 500.0, 1.0, 1.0)])
    x, v = scene.x.copy(), scene.v.copy()
    with pytest.raises(NewtonDidNotConverge, match=r"1 iteration\(s\): residual") as caught:
        ImplicitEuler(max_iterations=1).step(scene, 0.05)
    assert isinstance(caught.value, RuntimeError)
    assert caught.value.iterations == 1 and caught.value.residual > 0
    np.testing.assert_array_equal(scene.x, x)
    np.testing.assert_array_equal(scene.v, v)
    ImplicitEuler().step(scene, 0.05)  # converges with the default bound


def cloth_scene(side: int = 7) -> Scene:
    """A damped cloth of side x side particles (2 side^2 dofs), two corners fixed, slightly disturbed."""
    rng = np.random.default_rng(3)
    grid = np.array([(c, -r) for r in range(side) for c in range(side)], dtype=float) * 0.5
    pairs = [(p, p + 1) for p in range(side * side) if (p + 1) % side] + [(p, p + side) for p in range(side * (side - 1))]
    fixed = np.zeros(side * side, bool)
    fixed[[0, side - 1]] = True
    forces = [SpringForce(pairs, 200.0, 0.5, 0.5), SimpleGravityForce(0, -9.81), DragDampingForce(0.1)]
    return make_scene(grid.ravel() + rng.normal(0, 0.02, 2 * side * side), rng.normal(0, 0.1, 2 * side * side),
                      np.ones(side * side), fixed, forces)


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_dense_and_sparse_solves_agree(integrator):
    dense, sparse = cloth_scene(), cloth_scene()
    for _ in range(3):
        integrator(dense=True).step(dense, 0.02)
        integrator(dense=False).step(sparse, 0.02)
    np.testing.assert_allclose(sparse.v, dense.v, rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(sparse.x, dense.x, rtol=1e-13, atol=1e-13)


def test_a_force_without_jacobians_is_reported():
    class PlainDrag:  # a student's force with only energy and gradient
        def energy(self, x, v, m):
            return 0.0

        def add_gradient(self, x, v, m, grad):
            grad += 0.1 * v

    scene = make_scene([0, 0], [1, 0], [1], [False], [PlainDrag()])
    with pytest.raises(TypeError, match="PlainDrag has no add_jacobian_x"):
        LinearizedImplicitEuler().step(scene, 0.01)


def test_integrators_are_registered_by_scene_name():
    assert isinstance(make_integrator("linearized-implicit-euler"), LinearizedImplicitEuler)
    assert isinstance(make_integrator("implicit-euler"), ImplicitEuler)


@pytest.mark.parametrize("name", ["linearized-implicit-euler", "implicit-euler"])
def test_simulate_command_runs_an_implicit_integrator(name, tmp_path, capsys):
    out = tmp_path / "out.npz"
    scene = ASSETS / "SystemTests" / "test01symplectic.xml"  # the stiff multiple pendulum, first particle fixed
    assert main(["simulate", str(scene), "--integrator", name, "--duration", "0.2", "--no-progress", "-o", str(out)]) == 0
    assert name in capsys.readouterr().out
    with np.load(out) as data:
        x = data["x"]
    assert x.shape == (21, 14) and np.isfinite(x).all()
    np.testing.assert_array_equal(x[:, :2], 0.0)  # the fixed particle
    assert x[-1, 13] < 0  # the chain falls


def test_scipy_is_imported_only_for_a_sparse_solve():
    code = (
        "import sys\n"
        "from massspring.reference.cli import main\n"
        "scene = sys.argv[1]\n"
        "main(['simulate', scene, '--duration', '0.05', '--no-progress'])\n"
        "assert 'scipy' not in sys.modules, 'symplectic run imported scipy'\n"
        "main(['simulate', scene, '--duration', '0.05', '--no-progress', '--integrator', 'implicit-euler'])\n"
        "assert 'scipy' not in sys.modules, 'a 14-dof implicit run imported scipy'\n"
        "from massspring.reference.jacobian import implicit_matrix\n"
        "from massspring.reference.components import build_scene\n"
        "from massspring.reference.scene_file import load_scene\n"
        "implicit_matrix(build_scene(load_scene(scene)), 0.01, dense=False)\n"
        "assert 'scipy' in sys.modules\n"
    )
    scene = str(ASSETS / "SystemTests" / "test01symplectic.xml")
    subprocess.run([sys.executable, "-c", code, scene], cwd=REPO, check=True, capture_output=True, timeout=60)
