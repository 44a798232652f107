"""Stills, videos, image comparison and inline display."""

import numpy as np
import pytest

import opensim
from interrupts import interrupt_at


def test_a_still_is_the_golden_the_program_writes(source_dir):
    # tests/golden/rope/rope_00075.png: frame 75 at 320x180, 4x MSAA, the demo's overlays.
    s = opensim.Scene("rope")
    s.step(75)
    still = s.still(width=320, height=180)
    golden = source_dir / "tests/golden/rope/rope_00075.png"
    result = opensim.compare(str(golden), still, fail=0.012, fail_percent=0.5, hard_fail=0.3,
                             metric="flip")  # the golden tests' default thresholds
    assert result.passed, result.summary
    assert result.width == 320 and result.height == 180


def test_compare_gives_a_verdict_and_its_numbers():
    a = np.zeros((20, 30, 4), np.uint8)
    a[..., 3] = 255
    same = opensim.compare(a, a.copy())
    assert same.verdict == "identical" and same.passed and same.max_error == 0
    b = a.copy()
    b[3:5, 7:10, 0] = 51  # 6 pixels differ by 0.2 in red
    r = opensim.compare(a, b)
    assert r.verdict == "fail" and not r
    assert r.pixels_over_fail == 6
    assert r.max_error == pytest.approx(0.2)
    assert r.max_at == (7, 3, 0)
    assert opensim.compare(a, b, allow_failures=6).verdict == "pass"
    with pytest.raises(ValueError, match="20"):  # names both sizes
        opensim.compare(a, np.zeros((21, 30, 4), np.uint8))
    with pytest.raises(ValueError, match="metric|pixel"):
        opensim.compare(a, b, metric="psnr")
    with pytest.raises(OSError, match="nowhere.png"):
        opensim.compare("nowhere.png", a)


def test_image_pixels_are_a_view_and_save_round_trips(tmp_path):
    still = opensim.Scene("charges").still(width=64, height=36)
    still.pixels[0, 0] = (1, 2, 3, 255)
    path = tmp_path / "still.png"
    still.save(str(path))
    back = opensim.load_image(str(path))
    np.testing.assert_array_equal(back.pixels, still.pixels)
    assert still._repr_png_().startswith(b"\x89PNG")


def test_render_writes_an_mp4_that_shows_inline(tmp_path):
    s = opensim.Scene("rope")
    video = s.render(tmp_path / "rope.mp4", seconds=0.5, width=160, height=90)
    assert (tmp_path / "rope.mp4").stat().st_size > 1000
    assert s.frame == 14  # 15 frames drawn: 0 .. 14
    html = video._repr_html_()
    assert "data:video/mp4;base64," in html
    with pytest.raises(ValueError, match="overlay"):
        s.render(tmp_path / "bad.mp4", seconds=0.1, show="nothing")
    with pytest.raises(opensim.RenderError, match="even|size"):
        s.render(tmp_path / "odd.mp4", seconds=0.1, width=161, height=90)


def test_ctrl_c_stops_a_long_render_and_keeps_the_frames_done(tmp_path):
    s = opensim.Scene("charges")
    with interrupt_at(s, 3), pytest.raises(KeyboardInterrupt):
        s.render(tmp_path / "long.mp4", seconds=3600, width=160, height=90)
    assert 0 < s.frame < 3600 * 30
    assert (tmp_path / "long.mp4").stat().st_size > 0  # finished, playable
    assert not list(tmp_path.glob("*.partial"))
