"""The kernel's hot path runs without numba's reference counts (``_compile.jit_noalloc``).

That is safe only for functions that allocate no array and return none: a caller that counts would
release a reference the function never took. Numba refuses the first; the package's decorator refuses the
second at every build. These check that both refusals hold and that the hot path is compiled that way.
"""

import numpy as np
import pytest
from numba.core.errors import TypingError

from planing_env import _compile


def test_the_hot_path_is_compiled_without_refcounts():
    from planing_env import forces, hydrodynamics, kernel, wavefield
    from planing_env.envs import core, signals

    listed = {d.py_func for d in _compile.NO_REFCOUNT_DISPATCHERS}
    for hot in (kernel.advance_hull, kernel._stage, forces.hull_accelerations, hydrodynamics.strip_integrals,
                wavefield.grid_fields, signals.process_step, core._post_step):
        assert hot.py_func in listed
        assert hot.targetoptions.get("_nrt") is False
    assert kernel.advance.py_func not in listed  # it allocates (a thread's private copies)


def test_numba_refuses_an_allocation_without_refcounts():
    @_compile.jit_noalloc
    def allocates(n):
        return np.zeros(n).sum()

    _compile.NO_REFCOUNT_DISPATCHERS.remove(allocates)
    with pytest.raises(TypingError):
        allocates(3)


def test_a_build_without_refcounts_that_returns_an_array_is_refused():
    @_compile.jit_noalloc
    def returns_its_argument(a):
        return a

    @_compile.jit_noalloc
    def returns_a_tuple_with_an_array(a):
        return a[0], a

    @_compile.jit_noalloc
    def returns_a_number(a):
        return a[0] + 1.0

    for f in (returns_its_argument, returns_a_tuple_with_an_array, returns_a_number):
        _compile.NO_REFCOUNT_DISPATCHERS.remove(f)
    with pytest.raises(TypeError, match="must not return an array"):
        returns_its_argument(np.ones(2))
    with pytest.raises(TypeError, match="must not return an array"):
        returns_a_tuple_with_an_array(np.ones(2))
    assert returns_a_number(np.ones(2)) == 2.0
