"""The batched least-squares virtual point against the one-set estimator (issue 14, item 2).

``vp_least_squares_batch`` must give what ``vp_least_squares`` gives item by item -- to the bit,
because the simulated datasets' bytes depend on it -- and reject the same degenerate inputs.
"""

from __future__ import annotations

import numpy as np
import pytest

from vprun.virtual_point import DegenerateLinesError, vp_least_squares, vp_least_squares_batch


def _item_by_item(p, d):
    return np.array([vp_least_squares(p[k], d[k]) for k in range(p.shape[0])])


@pytest.mark.parametrize("n_lines", [2, 3, 8, 9, 17, 99, 101, 300])
@pytest.mark.parametrize("scale", [1e-3, 1.0, 1e3])
def test_batch_equals_item_by_item_on_random_lines(n_lines, scale):
    rng = np.random.default_rng(n_lines)
    # points around a far-off centre, directions of very different lengths (as GRF in N)
    p = rng.normal(size=(40, n_lines, 2)) * scale + rng.normal(size=(40, 1, 2)) * 10.0
    d = rng.normal(size=(40, n_lines, 2)) * rng.uniform(0.1, 2000.0, size=(40, n_lines, 1))
    keep = []
    for k in range(p.shape[0]):
        try:
            vp_least_squares(p[k], d[k])
            keep.append(k)
        except DegenerateLinesError:  # a random pair of lines can be nearly parallel
            pass
    assert len(keep) >= 30
    p, d = p[keep], d[keep]
    got = vp_least_squares_batch(p, d)
    ref = _item_by_item(p, d)
    assert got.shape == (len(keep), 2)
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12 * scale)
    np.testing.assert_array_equal(got, ref)  # the same operations in the same order
    # a stack of one (the layout of a single step) too
    np.testing.assert_array_equal(vp_least_squares_batch(p[:1], d[:1]), ref[:1])


def test_batch_recovers_a_common_point_exactly_enough():
    rng = np.random.default_rng(7)
    vp = np.array([0.05, 0.3])
    angles = rng.uniform(-0.5, 0.5, size=(5, 50))
    d = np.stack([np.sin(angles), np.cos(angles)], axis=-1)
    p = vp + rng.uniform(-1.0, 0.0, size=(5, 50, 1)) * d
    np.testing.assert_allclose(vp_least_squares_batch(p, d), np.tile(vp, (5, 1)), atol=1e-12)


def test_nearly_degenerate_but_valid_items_agree():
    # lines spread over a small angle (just above the parallel threshold), far from the origin
    n = 60
    angles = np.linspace(-0.02, 0.02, n)
    d = np.column_stack([np.sin(angles), np.cos(angles)])
    p = np.array([1e3, -2e3]) + np.linspace(0.0, 1.0, n)[:, None] * d
    pb, db = np.stack([p, p + 1.0]), np.stack([d, 3.0 * d])
    np.testing.assert_array_equal(vp_least_squares_batch(pb, db), _item_by_item(pb, db))


@pytest.mark.parametrize(
    ("bad", "match"),
    [
        ("parallel", "parallel"),
        ("zero", "non-zero"),
        ("nan", "non-finite"),
        ("inf", "non-finite"),
    ],
)
def test_degenerate_items_are_rejected_as_one_at_a_time(bad, match):
    rng = np.random.default_rng(11)
    p = rng.normal(size=(4, 6, 2))
    d = rng.normal(size=(4, 6, 2))
    if bad == "parallel":
        d[2] = [1.0, 2.0]
    elif bad == "zero":
        d[2, 3] = 0.0
    elif bad == "nan":
        p[2, 1, 0] = np.nan
    else:
        d[2, 0, 1] = np.inf
    with pytest.raises(DegenerateLinesError, match=match):
        vp_least_squares(p[2], d[2])
    with pytest.raises(DegenerateLinesError, match=r"item 2"):
        vp_least_squares_batch(p, d)
    # the other items alone are fine and unchanged
    good = [0, 1, 3]
    np.testing.assert_array_equal(
        vp_least_squares_batch(p[good], d[good]), _item_by_item(p[good], d[good])
    )


def test_shapes_and_too_few_lines():
    with pytest.raises(ValueError, match=r"\(k, n, 2\)"):
        vp_least_squares_batch(np.zeros((3, 2)), np.ones((3, 2)))
    with pytest.raises(ValueError, match=r"\(k, n, 2\)"):
        vp_least_squares_batch(np.zeros((2, 3, 2)), np.ones((2, 4, 2)))
    with pytest.raises(DegenerateLinesError, match="at least 2 lines"):
        vp_least_squares_batch(np.zeros((2, 1, 2)), np.ones((2, 1, 2)))
    assert vp_least_squares_batch(np.zeros((0, 5, 2)), np.ones((0, 5, 2))).shape == (0, 2)
