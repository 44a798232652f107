"""Particle systems, springs, forces and simulations built from Python, checked against
analytic solutions and the conservation laws."""
import math

import numpy as np
import pytest

import opensim


def test_particle_system_views_write_through():
    ps = opensim.ParticleSystem()
    assert ps.add([0, 0, 0]) == 0
    assert ps.add_many(np.arange(12.0).reshape(4, 3), mass=2.0) == 1
    assert len(ps) == 5
    x = ps.positions
    assert x.shape == (5, 3) and x.flags.writeable
    x[0] = (1, 2, 3)
    np.testing.assert_array_equal(ps.position(0), [1, 2, 3])
    np.testing.assert_array_equal(ps.masses, [1, 2, 2, 2, 2])
    assert not ps.masses.flags.writeable  # set_mass keeps the inverse masses consistent
    ps.set_mass(0, 4.0)
    assert ps.mass(0) == 4.0


def test_bad_particles_and_springs_raise():
    ps = opensim.ParticleSystem()
    with pytest.raises(ValueError, match="mass"):
        ps.add([0, 0, 0], mass=0)
    with pytest.raises(IndexError, match="out of range"):
        ps.position(3)
    with pytest.raises(ValueError):
        ps.add_many(np.zeros((4, 2)))
    springs = opensim.SpringList()
    with pytest.raises(ValueError):
        springs.add(1, 1, rest=1, ks=1)
    sim = opensim.Simulation()
    sim.particles.add([0, 0, 0])
    sim.add(opensim.SpringForce(_one_spring(0, 7)))
    with pytest.raises(ValueError, match="7"):  # names the particle the system lacks
        sim.step(0.01)
    with pytest.raises(ValueError, match="rk4"):
        opensim.Simulation("leapfrog")


def _one_spring(i, j, rest=1.0, ks=10.0, kd=0.0):
    springs = opensim.SpringList()
    springs.add(i, j, rest, ks, kd)
    return springs


def test_potential_energies_are_the_analytic_ones():
    ps = opensim.ParticleSystem()
    ps.add([0, 0, 0], mass=2, charge=1)
    ps.add([3, 4, 0], mass=3, charge=-2)  # r = 5
    assert opensim.SpringForce(_one_spring(0, 1, rest=2, ks=10)).potential_energy(ps) == pytest.approx(
        10 / 2 * (5 - 2) ** 2)
    assert opensim.PairwiseCoulomb(C=200).potential_energy(ps) == pytest.approx(200 * 1 * -2 / 5)
    assert opensim.PairwiseGravitation(G=1).potential_energy(ps) == pytest.approx(-1 * 2 * 3 / 5)
    assert opensim.Weight([0, -9, 0]).potential_energy(ps) == pytest.approx(3 * 9 * 4)
    assert opensim.Viscosity(0.5).potential_energy(ps) is None


def test_rk4_is_exact_on_a_ballistic_path():
    # x(t) = x0 + v0 t + g t^2 / 2 is quadratic: RK4 (order 4) integrates it exactly.
    sim = opensim.Simulation("rk4")
    sim.particles.add([0, 10, 0], [3, 4, 0])
    sim.add(opensim.Weight([0, -9.81, 0]))
    sim.run(100, 0.01)
    t = sim.time
    assert t == pytest.approx(1.0)
    np.testing.assert_allclose(sim.positions[0], [3 * t, 10 + 4 * t - 9.81 * t * t / 2, 0], atol=1e-12)


def test_a_spring_oscillates_with_its_period_to_rk4s_order():
    # A particle of mass m on a spring ks from a pinned one: x(t) = rest + A cos(w t),
    # w = sqrt(ks / m). RK4's global error is O(h^4): halving h cuts it ~16x. The error is
    # taken in phase space, (x, v / w): at the turning point x alone would see only the
    # amplitude's error, which is of higher order.
    def error(steps_per_period):
        sim = opensim.Simulation("rk4")
        sim.particles.add([0, 0, 0])
        sim.particles.add([1.5, 0, 0], mass=2.0)
        sim.particles.block(0)
        sim.add(opensim.SpringForce(_one_spring(0, 1, rest=1.0, ks=8.0)))
        period = 2 * math.pi / math.sqrt(8.0 / 2.0)
        sim.run(steps_per_period, period / steps_per_period)
        return math.hypot(sim.positions[1, 0] - 1.5, sim.velocities[1, 0] / math.sqrt(8.0 / 2.0))

    coarse, fine = error(40), error(80)
    assert fine < 1e-5
    assert 16 / 1.5 < coarse / fine < 16 * 1.5


def test_pairwise_forces_conserve_momentum_and_energy():
    sim = opensim.Simulation("rk4")
    ps = sim.particles
    ps.add([-1, 0, 0], [0, -0.5, 0], mass=1.0)
    ps.add([1, 0, 0], [0, 0.5, 0], mass=1.0)
    sim.add(opensim.PairwiseGravitation(G=1.0))
    e0 = sim.energy
    sim.run(1000, 1e-3)
    momentum = (ps.masses[:, None] * ps.velocities).sum(axis=0)
    np.testing.assert_allclose(momentum, 0, atol=1e-12)
    assert sim.energy == pytest.approx(e0, rel=1e-9)


def test_forces_are_the_objects_added_and_stay_tunable():
    sim = opensim.Simulation()
    sim.particles.add([0, 0, 0], [1, 0, 0])
    drag = sim.add(opensim.Viscosity(0.0))
    assert sim.forces[0] is drag
    drag.k = 1.0  # f = -k v: v(t) = v0 exp(-k t / m)
    sim.run(1000, 1e-3)
    assert sim.velocities[0, 0] == pytest.approx(math.exp(-1.0), rel=1e-9)


def test_a_plane_collider_bounces():
    sim = opensim.Simulation("rk4")
    sim.particles.add([0, 1, 0], [0, -2, 0])
    sim.add_plane_collider([0, 1, 0], 0.0, alpha=1.0)
    sim.run(100, 0.01)  # reaches the floor at t = 0.5, back at y = 1 at t = 1
    assert sim.positions[0, 1] == pytest.approx(1.0, abs=1e-9)
    assert sim.velocities[0, 1] == pytest.approx(2.0)


def test_a_blown_up_state_raises_simulation_error_and_keeps_the_last_good_state():
    sim = opensim.Simulation("euler")
    sim.particles.add([0, 0, 0])
    sim.particles.add([0, 0, 0])  # coincident: 1/r^2 is infinite
    sim.add(opensim.PairwiseCoulomb(C=1.0))
    with pytest.raises(opensim.SimulationError, match="non-finite"):
        sim.step(0.01)
    np.testing.assert_array_equal(sim.positions, 0)
    assert sim.time == 0


def test_views_of_a_simulation_outlive_the_python_name():
    sim = opensim.Simulation()
    sim.particles.add([5, 6, 7])
    x = sim.positions
    del sim
    np.testing.assert_array_equal(x, [[5, 6, 7]])


def test_a_scene_built_in_python_steps_frames_and_renders():
    sim = opensim.Simulation("rk4")
    sim.particles.add_many(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], float))
    sim.particles.block(0)
    springs = opensim.SpringList()
    springs.add(0, 1, 1.0, 50.0, 0.5)
    springs.add(1, 2, 1.0, 50.0, 0.5)
    sim.add(opensim.SpringForce(springs))
    sim.add(opensim.Weight([0, -9, 0]))
    scene = opensim.Scene(sim, fps=30, dt=1 / 120)
    scene.step(30)
    assert scene.time == pytest.approx(1.0)
    assert sim.time == scene.time  # the same simulation, shared
    np.testing.assert_array_equal(scene.positions, sim.positions)
    with pytest.raises(ValueError, match="error measure"):
        scene.error()
    image = scene.still(width=160, height=90)
    pixels = image.pixels
    assert pixels.shape == (90, 160, 4)
    assert pixels[..., :3].std() > 1  # something drawn, not a flat background
