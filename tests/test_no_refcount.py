"""The kernel's hot path runs without numba's reference counts (``_compile.jit_noalloc``).

That is safe only for functions that allocate no array and return none: a caller that counts would
release a reference the function never took. Numba enforces the first; this checks the second on every
such function the env compiles, and that the option still does what it says.
"""

import numpy as np
import pytest
from numba.core import types
from numba.core.errors import TypingError

from planing_env import _compile


def _holds_array(t) -> bool:
    if isinstance(t, types.Array):
        return True
    if isinstance(t, (types.BaseTuple,)):
        return any(_holds_array(e) for e in t.types)
    return False


def test_no_function_without_refcounts_returns_an_array():
    import gymnasium as gym

    import planing_env  # noqa: F401
    from planing_env import forces, hydrodynamics, kernel
    from planing_env.envs import core, signals

    env = gym.make("PlaningHull-v1", episode_s=1.0)
    env.reset(seed=0)
    env.step(np.zeros(2, dtype=np.float32))
    vec = gym.make_vec("PlaningHull-v1", num_envs=2, vectorization_mode="vector_entry_point")
    vec.reset(seed=0)
    vec.step(np.zeros((2, 2), dtype=np.float32))

    listed = {d.py_func for d in _compile.NO_REFCOUNT_DISPATCHERS}
    for hot in (kernel.advance_hull, kernel._stage, hydrodynamics.strip_integrals, forces.evaluate_state,
                signals.process_step, core._post_step):
        assert hot.py_func in listed
    assert kernel.advance.py_func not in listed  # it allocates (a thread's private copies)
    compiled = 0
    for dispatcher in _compile.NO_REFCOUNT_DISPATCHERS:
        assert dispatcher.targetoptions.get("_nrt") is False
        for signature in dispatcher.nopython_signatures:
            compiled += 1
            assert not _holds_array(signature.return_type), (dispatcher.py_func.__qualname__, signature)
    assert compiled >= 10


def test_numba_refuses_an_allocation_without_refcounts():
    @_compile.jit_noalloc
    def allocates(n):
        return np.zeros(n).sum()

    _compile.NO_REFCOUNT_DISPATCHERS.remove(allocates)
    with pytest.raises(TypingError):
        allocates(3)
