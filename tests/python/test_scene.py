"""Builtin demos from Python: parameters, stepping, views, energies, the error measure."""
import gc

import numpy as np
import pytest

import opensim
from interrupts import interrupt_at


def test_rope_steps_to_one_second_at_30_fps():
    s = opensim.Scene("rope")
    s.step(30)
    assert s.frame == 30
    assert s.time == pytest.approx(1.0, abs=1e-12)
    assert s.positions.shape == (20, 3)


def test_stepping_from_python_matches_the_cpp_state_hash(source_dir):
    # tests/golden/state_hashes.txt is written by the C++ golden tests: NAME FRAMES N HASH ...
    lines = (source_dir / "tests/golden/state_hashes.txt").read_text().splitlines()
    rows = [line.split() for line in lines if line and not line.startswith("#")]
    for name in ("rope", "cloth", "charges"):
        frames, count, digest = next(r[1:4] for r in rows if r[0] == name)
        s = opensim.Scene(name)
        for _ in range(int(frames)):  # one call a frame: the binding's per-call path
            s.step()
        assert len(s.positions) == int(count)
        assert s.state_hash == int(digest, 16), name


def test_positions_are_read_only_views_that_follow_the_simulation():
    s = opensim.Scene("rope")
    x = s.positions
    assert not x.flags.writeable and not x.flags.owndata
    with pytest.raises(ValueError):
        x[0, 0] = 1.0
    before = x.copy()
    s.step(10)
    assert np.shares_memory(x, s.positions)
    assert not np.array_equal(before, x)  # the same memory, now holding frame 10
    np.testing.assert_array_equal(x, s.positions)


def test_a_view_keeps_its_scene_alive():
    x = opensim.Scene("rope", particles=7, spacing=3).positions
    gc.collect()
    np.testing.assert_array_equal(x[:, 2], 3.0 * np.arange(7))
    np.testing.assert_array_equal(x[:, 1], 100.0)


def test_parameters_reach_the_demo():
    assert opensim.Scene("rope", particles=5).positions.shape == (5, 3)
    soft, stiff = opensim.Scene("rope"), opensim.Scene("rope", ks=200)
    soft.step(60)
    stiff.step(60)

    def longest_spring(scene):
        return np.linalg.norm(np.diff(scene.positions, axis=0), axis=1).max()

    # Rest length 10: a stiffer rope stretches less under the same weight.
    assert 10 < longest_spring(stiff) < longest_spring(soft)
    assert "ks=200" in stiff.params


def test_bad_parameters_raise_value_error_with_the_cpp_message():
    with pytest.raises(opensim.ParamError, match=r"ks.*out of range"):
        opensim.Scene("rope", ks=-1)
    with pytest.raises(ValueError, match="unknown parameter .stiffness.; valid parameters: .*ks"):
        opensim.Scene("rope", stiffness=3)
    with pytest.raises(ValueError, match="unknown demo 'ropes'.*rope"):
        opensim.Scene("ropes")
    with pytest.raises(ValueError, match="integrator"):
        opensim.Scene("rope", integrator="leapfrog")
    assert issubclass(opensim.ParamError, ValueError)


def test_a_scene_file_is_the_same_run_as_its_builtin(source_dir, tmp_path):
    by_name, by_file = opensim.Scene("rope"), opensim.Scene(str(source_dir / "scenes/rope.toml"))
    by_name.step(30)
    by_file.step(30)
    assert np.array_equal(by_name.positions, by_file.positions)
    bad = tmp_path / "bad.toml"
    bad.write_text((source_dir / "scenes/rope.toml").read_text().replace("[solver]", "[solver]\nintegrater = 1", 1))
    with pytest.raises(ValueError, match=r"bad\.toml:\d+:\d+:.*did you mean"):
        opensim.Scene(str(bad))


def test_energies_at_rest_are_the_weights_potential():
    # At t = 0 the rope is at rest on the line y = 100 with every spring at its rest length:
    # the only energy is the weight's potential, sum m g y = 20 * 1 * 9 * 100.
    s = opensim.Scene("rope")
    assert s.kinetic_energy == 0.0
    assert s.potential_energy == pytest.approx(20 * 9 * 100, rel=1e-15)
    assert s.potential_energies == {"SpringForce": 0.0, "ConstantAcceleration": 18000.0}
    assert opensim.Scene("rope", drag=1).potential_energies["Viscosity"] is None
    s.step(15)
    assert s.kinetic_energy > 0
    assert s.energy == pytest.approx(s.kinetic_energy + s.potential_energy)


def test_the_default_solver_meets_the_demos_own_tolerance():
    s = opensim.Scene("rope")
    assert s.error() == 0.0  # frame 0: the reference starts from the same state
    tolerance = s.error_measure["tolerance"]
    worst = 0.0
    for _ in range(30):
        s.step()
        worst = max(worst, s.error())
    assert 0 < worst <= tolerance
    coarse = opensim.Scene("rope", integrator="euler")
    coarse.step(30)
    assert coarse.error() > worst


def test_an_error_measure_without_reference():
    s = opensim.Scene("fireworks")
    s.step(10)
    assert s.error() >= 0.0


def test_ctrl_c_stops_a_long_step_and_the_scene_stays_usable():
    s = opensim.Scene("cloth")
    with interrupt_at(s, 5), pytest.raises(KeyboardInterrupt):
        s.step(1_000_000)
    stopped = s.frame
    assert 0 < stopped < 1_000_000
    s.step()
    assert s.frame == stopped + 1


def test_the_builtin_table():
    names = opensim.demos()
    assert names[0] == "charges" and "rope" in names and len(names) == 14
    info = opensim.demo_info("rope")
    assert info["section"] == "5.1.3"
    assert any(p["key"] == "ks" for p in info["params"])
