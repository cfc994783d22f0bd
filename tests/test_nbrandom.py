"""shapedsl.backends.numba.nbrandom (CPython's random in numba-jitted code) equals CPython's random.Random,
draw by draw, over many seeds: every float exactly, every int, every index, and the errors."""
from __future__ import annotations

import random

import numpy as np
import pytest

nb = pytest.importorskip("shapedsl.backends.numba.nbrandom")

SEEDS = [0, 1, 2, 7, 42, -5, 2 ** 31, 2 ** 32 - 1, 2 ** 32, 2 ** 32 + 5, 2 ** 63 - 1, -(2 ** 63) + 1,
         2 ** 64 + 12345, 3 ** 60, 10 ** 30] + list(range(100, 140))


@pytest.mark.parametrize("seed", SEEDS)
def test_draws_equal_cpython(seed):
    py, st = random.Random(seed), nb.seeded(seed)
    for _ in range(700):          # past one twist of the 624 words
        assert nb.random(st) == py.random()
    for k in (0, 1, 5, 31, 32, 33, 48, 63):
        assert nb.getrandbits(st, k) == py.getrandbits(k)
    for n in (1, 2, 3, 7, 10, 1000, 2 ** 31 + 1, 2 ** 40 + 3, 2 ** 62 + 1):
        assert nb.randbelow(st, n) == py._randbelow(n)
    for a, b in ((0, 0), (-3, 4), (1, 6), (-(2 ** 40), 2 ** 41)):
        assert nb.randint(st, a, b) == py.randint(a, b)
    for args in ((0, 10, 1), (5, -5, -2), (3, 100, 7), (-50, 50, 3)):
        assert nb.randrange(st, *args) == py.randrange(*args)
    assert nb.randrange1(st, 17) == py.randrange(17)
    for a, b in ((0.0, 1.0), (-2.5, 3.25), (5.0, 5.0), (1e9, -1e-9)):
        assert nb.uniform(st, a, b) == py.uniform(a, b)
    for n in (1, 4, 9):
        assert nb.choice(st, n) == py.choice(range(n))
    pop = list(range(11))
    assert list(nb.choices(st, 11, 7)) == py.choices(pop, k=7)
    w = [0.5, 2.0, 0.0, 1.25, 3.0, 0.1, 1.0, 1.0, 2.0, 0.3, 4.0]
    assert list(nb.choices_weighted(st, np.array(w), 9)) == py.choices(pop, weights=w, k=9)
    iw = [3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5]
    assert list(nb.choices_weighted(st, np.array(iw, dtype=np.float64), 5)) == py.choices(pop, weights=iw, k=5)
    cum = np.cumsum(w)
    assert list(nb.choices_cum(st, cum, 4)) == py.choices(pop, cum_weights=list(cum), k=4)
    for n in (0, 1, 2, 10, 50):
        arr = np.arange(n)
        x = list(range(n))
        nb.shuffle(st, arr)
        py.shuffle(x)
        assert list(arr) == x
    for n, k in ((5, 0), (5, 5), (10, 3), (30, 6), (200, 7), (10 ** 6, 12), (50, 50)):
        assert list(nb.sample(st, n, k)) == py.sample(range(n), k)
    for mu, sigma in ((0.0, 1.0), (2.0, 0.5), (-1.0, 3.0)):
        assert nb.gauss(st, mu, sigma) == py.gauss(mu, sigma)
        assert nb.normalvariate(st, mu, sigma) == py.normalvariate(mu, sigma)
    assert nb.gauss(st, 0.0, 1.0) == py.gauss(0.0, 1.0)      # the cached second value
    assert nb.random(st) == py.random()


@pytest.mark.parametrize("seed", [0, 1, 99, -99, 2 ** 33 + 1, 2 ** 63 - 1, -(2 ** 63) + 1])
def test_jitted_seed_int_equals_random_seed(seed):
    st = nb.new_state()
    nb.seed_int(st, seed)
    py = random.Random(seed)
    assert [nb.random(st) for _ in range(10)] == [py.random() for _ in range(10)]


def test_errors_as_cpython():
    st = nb.seeded(3)
    for fn, args in ((nb.randrange, (5, 5, 1)), (nb.randrange, (0, 10, 0)), (nb.randrange, (0, 10, -1)),
                     (nb.randrange1, (0,)), (nb.sample, (3, 4)), (nb.sample, (3, -1)),
                     (nb.choices_cum, (np.zeros(3), 2)), (nb.choices_cum, (np.array([1.0, np.inf]), 2))):
        with pytest.raises(ValueError):
            fn(st, *args)
    with pytest.raises(IndexError):
        nb.choice(st, 0)
