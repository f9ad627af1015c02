"""The one set of numba options every compiled function of planing-env uses, and the cache they share.

**Options.** No nnan/ninf: the kernel tests for non-finite states, and fast-math would let LLVM assume
them away. ``error_model="numpy"`` drops Python's zero-division checks from the hot loops (a division by
zero gives inf/nan, which the status check then catches).

**Cache.** numba's own ``cache=True`` keys each function on its own source file only, so an edit of a
function in another module that is inlined or called (``hydrodynamics._node_loads`` inside
``kernel.advance``), of a module constant baked into the machine code (``hull.GRAVITY``), or of the
options above would leave a stale kernel running. Here every compiled function of the package shares
one cache directory named after :data:`SOURCE_HASH`, a hash of the bytes of every compiled module, of
every package module those import (transitively), and of the numba version. Any edit of those files
gives a new directory, so a stale kernel cannot be loaded; going back to the same sources finds the
old one again. The directory is the first writable of

1. ``$NUMBA_CACHE_DIR/planing-env/numba-<hash>`` when ``NUMBA_CACHE_DIR`` is set;
2. ``planing_env/__pycache__/numba-<hash>`` (next to the sources, as numba's own default);
3. the user cache directory, ``~/.cache/planing-env/numba-<hash>`` on Linux (an installed, read-only
   package);

and without any, functions are compiled in every process (with a warning). Only directories named
``numba-<16 hex digits>`` in those roots are pruned, keeping the ones last used (:data:`KEEP`).

**Reference counts.** numba counts references to every array argument and view a function makes (a
call into the runtime, an atomic add, per count), and prunes only the pairs it can prove redundant: in
the RK stage and the strip integrals most survived, ~15% of the kernel's time. The hot path is compiled
with :data:`jit_noalloc` (numba's ``_nrt=False``): no counts at all. That is safe for a function that
allocates nothing (numba then refuses to compile an allocation) and returns no array (a caller that
counts would release a reference it was never given; a build that returns one raises): the arrays it
touches belong to its caller, alive for the whole call. The entry points that allocate
(``kernel.advance``, which copies a hull's tables for a thread) keep the counts.

**Compiled in a child process.** A kernel compiled in a process rounds some last bits differently from
the same kernel loaded from the cache (measured: float64 states ~1e-12 apart from the first step, rewards
~1e-9 over an episode), because numba links a freshly built callee differently from one it loaded. So a
process that misses the cache for a package function does not compile it itself: it runs
``planing-env compile`` in a child process, which fills the cache with every kernel the envs use, and
then loads them from there, as every later process does. Same seed, same numbers, in any process. A
function the child does not build (the energy audit, the renderer's pressures) still compiles in place,
and is then loaded from the cache by later processes; without a writable cache, or with
``PLANING_ENV_COMPILE_IN_PROCESS=1``, everything compiles in place.

The first compilation of a process prints one line to stderr (``PLANING_ENV_QUIET=1`` silences it).
Nothing of this runs on a call of an already compiled function: numba consults the cache only when it
compiles.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile
import warnings
from functools import cache, partial
from pathlib import Path

import numba
from numba import njit

FASTMATH = {"nsz", "arcp", "contract", "afn", "reassoc"}
OPTIONS = {"nogil": True, "error_model": "numpy", "fastmath": FASTMATH}

PACKAGE_DIR = Path(__file__).resolve().parent
KEEP = 3  # hash directories kept per cache root: the current one and the two used last before it
QUIET_ENV = "PLANING_ENV_QUIET"
IN_PROCESS_ENV = "PLANING_ENV_COMPILE_IN_PROCESS"  # 1: compile in this process, no child
CHILD_ENV = "PLANING_ENV_COMPILE_CHILD"  # set in the child itself
COMPILE_MESSAGE = ("planing-env: compiling the physics kernel (first use after install or an edit, ~30 s; "
                   "`planing-env compile` does it ahead)…")

_HASH_DIR = re.compile(r"numba-[0-9a-f]{16}")
_RELATIVE_IMPORT = re.compile(r"^[ \t]*from[ \t]+(\.+)([\w.]*)[ \t]+import[ \t]+(\([^)]*\)|[^\n#]*)", re.M)
_ABSOLUTE_IMPORT = re.compile(r"^[ \t]*(?:from|import)[ \t]+" + PACKAGE_DIR.name + r"((?:\.\w+)*)", re.M)
_USES_COMPILE = re.compile(r"^[ \t]*from[ \t]+\.+_compile[ \t]+import", re.M)


# --------------------------------------------------------------------------------------------------
# The cache key
# --------------------------------------------------------------------------------------------------
def _module_file(root: Path, dotted: str) -> Path | None:
    """The file of the package module ``dotted`` (relative to ``root``; "" is the package itself)."""
    base = root.joinpath(*dotted.split(".")) if dotted else root
    for candidate in (base.with_suffix(".py") if dotted else None, base / "__init__.py"):
        if candidate is not None and candidate.is_file():
            return candidate
    return None


def _imported_files(path: Path, text: str, root: Path) -> set[Path]:
    """Package files that ``path`` imports (a lexical scan that errs on the side of including too much)."""
    found = set()
    here = path.parent.relative_to(root).parts
    for dots, module, names in _RELATIVE_IMPORT.findall(text):
        up = len(dots) - 1
        if up > len(here):
            continue
        parts = [*here[: len(here) - up], *(module.split(".") if module else [])]
        dotted = ".".join(parts)
        # `from . import signals as sig`: the names may be submodules; the rest come from `dotted`.
        names = re.findall(r"\w+", re.sub(r"\bas\s+\w+", "", names))
        subs = [_module_file(root, f"{dotted}.{name}" if dotted else name) for name in names]
        found.update(sub for sub in subs if sub is not None)
        target = _module_file(root, dotted)
        if target is not None and (not names or None in subs):
            found.add(target)
    for (dotted,) in (m.groups() for m in _ABSOLUTE_IMPORT.finditer(text)):
        target = _module_file(root, dotted.lstrip("."))
        if target is not None:
            found.add(target)
    return found


def compiled_sources(root: Path = PACKAGE_DIR) -> list[Path]:
    """The files the compiled code depends on: the modules that import this one, and what they import.

    Sorted by their path relative to ``root``. This module is always among them (its options are not
    part of numba's own cache key).
    """
    texts: dict[Path, str] = {}
    for path in sorted(root.rglob("*.py")):
        try:
            texts[path] = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            continue
    todo = [p for p, t in texts.items() if _USES_COMPILE.search(t)]
    todo.append(root / "_compile.py")
    seen: set[Path] = set()
    while todo:
        path = todo.pop()
        if path in seen or path not in texts:
            continue
        seen.add(path)
        todo.extend(_imported_files(path, texts[path], root) - seen)
    return sorted(seen, key=lambda p: p.relative_to(root).as_posix())


EXTENSIONS_ENV = "PLANING_ENV_EXTENSIONS"  # comma-separated modules that extend the package's tables


def extension_names() -> tuple[str, ...]:
    """The extension modules named in ``$PLANING_ENV_EXTENSIONS`` (see :func:`extension_modules`)."""
    return tuple(n.strip() for n in os.environ.get(EXTENSIONS_ENV, "").split(",") if n.strip())


def _extension_files() -> list[Path]:
    import importlib.util

    files = []
    for name in extension_names():
        spec = importlib.util.find_spec(name)
        if spec is None or not spec.origin:
            raise ImportError(f"{EXTENSIONS_ENV}: no module {name!r}")
        files.append(Path(spec.origin))
    return files


def extension_modules() -> list:
    """The extension modules, imported: a table that may be extended (the actuator table, the observation
    table) calls their hooks (``register_actuators``, ``register_channels``) before it freezes. Their source
    is part of :data:`SOURCE_HASH`: the kernel they build has its own cache directory."""
    import importlib

    return [importlib.import_module(name) for name in extension_names()]


def run_extension_hooks(hook_name: str, register) -> None:
    """Call every extension module's ``hook_name(register)`` that it defines (a table's registrations)."""
    for module in extension_modules():
        hook = getattr(module, hook_name, None)
        if hook is not None:
            hook(register)


def check_registration(item, row_type: type, names, *, frozen: bool, param: str, noun: str, table: str,
                       hook_name: str) -> None:
    """The guard of a table's registration function (``register_actuator``, ``register_channel``): the table
    still open (``frozen`` false, else RuntimeError naming the hook to register from), ``item`` (the
    function's parameter ``param``) a ``row_type``, its ``name`` not among ``names`` (else ValueError)."""
    if frozen:
        raise RuntimeError(f"the {table} table is frozen (the package is imported): register {_a(noun)} from "
                           f"an extension module named in ${EXTENSIONS_ENV} ({hook_name}(register))")
    if not isinstance(item, row_type):
        raise ValueError(f"{param} must be {_a(row_type.__name__)}, got {type(item).__name__}")
    if item.name in names:
        raise ValueError(f"{noun} {item.name!r} is in the table already")


def _a(word: str) -> str:
    return f"{'an' if word[0].lower() in 'aeiou' else 'a'} {word}"


def source_hash(root: Path = PACKAGE_DIR, *, extensions: bool = True) -> str:
    """16 hex digits of the SHA-256 of the compiled sources (paths and bytes), the extension modules'
    sources (:func:`extension_modules`) and the numba version."""
    h = hashlib.sha256(f"numba {numba.__version__}\0".encode())
    for path in compiled_sources(root):
        h.update(path.relative_to(root).as_posix().encode() + b"\0")
        h.update(path.read_bytes() + b"\0")
    for path in _extension_files() if extensions else ():
        h.update(b"extension\0" + path.read_bytes() + b"\0")
    return h.hexdigest()[:16]


SOURCE_HASH = source_hash()


# --------------------------------------------------------------------------------------------------
# The cache directory
# --------------------------------------------------------------------------------------------------
def cache_roots() -> list[Path]:
    """Where hash directories may live, in order of preference."""
    roots = []
    if numba.config.CACHE_DIR:
        roots.append(Path(numba.config.CACHE_DIR) / "planing-env")
    roots.append(PACKAGE_DIR / "__pycache__")
    from numba.misc.appdirs import AppDirs

    roots.append(Path(AppDirs(appname="planing-env", appauthor=False).user_cache_dir))
    return roots


def _writable_dir(path: Path) -> bool:
    try:
        path.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
    except OSError:
        return False
    return True


def prune(root: Path, current: Path, keep: int = KEEP) -> list[Path]:
    """Remove the hash directories of ``root`` but ``current`` and the ``keep - 1`` used last.

    Only directories named ``numba-<16 hex digits>`` are touched. Returns the removed ones.
    """
    try:
        others = [p for p in root.iterdir() if p != current and p.is_dir() and _HASH_DIR.fullmatch(p.name)]
        others.sort(key=lambda p: p.stat().st_mtime, reverse=True)
    except OSError:
        return []
    removed = others[max(keep - 1, 0):]
    for path in removed:
        shutil.rmtree(path, ignore_errors=True)
    return removed


def _choose_cache_dir(digest: str = SOURCE_HASH) -> Path | None:
    """The first writable hash directory; marks it used (mtime) and prunes its root when it is new."""
    name = f"numba-{digest}"
    for root in cache_roots():
        path = root / name
        new = not path.is_dir()
        if not _writable_dir(path):
            continue
        try:
            os.utime(path)  # the last use, for prune()
        except OSError:
            pass
        if new:
            prune(root, path)
        return path
    warnings.warn("planing-env: no writable cache directory (tried "
                  + ", ".join(str(r) for r in cache_roots())
                  + "); numba compiles the kernel in every process", RuntimeWarning, stacklevel=3)
    return None


_cache_dir: Path | None = None
_cache_dir_chosen = False


def cache_dir() -> Path | None:
    """This process's cache directory (chosen on the first compiled function; None: no disk cache)."""
    global _cache_dir, _cache_dir_chosen
    if not _cache_dir_chosen:
        _cache_dir, _cache_dir_chosen = _choose_cache_dir(), True
    return _cache_dir


# --------------------------------------------------------------------------------------------------
# numba's cache, pointed at the hash directory
# --------------------------------------------------------------------------------------------------
# numba.core.caching has no public API to choose the directory of one function. The locator and the
# cache-implementation classes below are numba's own extension points (the classes its locators derive
# from); they are given to our dispatchers only, so other numba users of the process keep numba's
# default behaviour.
from numba.core import caching as _caching  # noqa: E402
from numba.core.dispatcher import Dispatcher  # noqa: E402

_announced = False
_compiled_here = False  # a package function was compiled in this process (not loaded from the cache)
_child_ran = False


@cache
def _file_hash(path: str, mtime_ns: int, size: int) -> str:
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def _announce() -> None:
    global _announced
    if _announced:
        return
    _announced = True
    if os.environ.get(QUIET_ENV, "").strip() not in ("", "0"):
        return
    print(COMPILE_MESSAGE, file=sys.stderr, flush=True)


class _HashDirLocator(_caching._CacheLocator):
    """Puts a function's cache into the hash directory (subdirectories follow the package's layout)."""

    def __init__(self, py_func, py_file: str, directory: Path):
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        try:
            sub = Path(py_file).resolve().parent.relative_to(PACKAGE_DIR)
            self.in_package = True
        except ValueError:  # a function outside the package (a test, a user's module)
            sub = Path(self.get_suitable_cache_subpath(py_file))
            self.in_package = False
        self._cache_path = str(directory / sub)

    def get_cache_path(self) -> str:
        return self._cache_path

    def get_source_stamp(self):
        # The hash already names the directory; the content hash of the function's own file (numba's
        # own stamp) keeps functions outside the package fresh as well.
        st = os.stat(self._py_file)
        return SOURCE_HASH, _file_hash(self._py_file, st.st_mtime_ns, st.st_size)

    def get_disambiguator(self) -> str:
        return str(self._lineno)

    @classmethod
    def from_function(cls, py_func, py_file):
        directory = cache_dir()
        if directory is None or not os.path.exists(py_file):
            return None
        self = cls(py_func, py_file, directory)
        try:
            self.ensure_cache_path()
        except OSError:
            return None
        return self


class _HashDirCacheImpl(_caching.CompileResultCacheImpl):
    """numba's CompileResult cache with our locator only (``NUMBA_CACHE_LOCATOR_CLASSES`` is not read)."""

    def __init__(self, py_func):
        self._lineno = py_func.__code__.co_firstlineno
        locator = _HashDirLocator.from_function(py_func, os.path.abspath(py_func.__code__.co_filename))
        if locator is None:
            raise OSError("no cache directory")
        self._locator = locator
        modname = os.path.splitext(os.path.basename(py_func.__code__.co_filename))[0]
        fullname = f"{modname}.{getattr(py_func, '__qualname__', py_func.__name__)}"
        self._filename_base = self.get_filename_base(fullname, getattr(sys, "abiflags", ""))


def compiled_in_process() -> bool:
    """Whether this process compiled a function of the package itself (rather than loading it)."""
    return _compiled_here


def _compile_in_child() -> bool:
    """Fill the cache from a child process (``planing-env compile``), once per process; True if it ran."""
    global _child_ran
    if _child_ran or os.environ.get(CHILD_ENV) or os.environ.get(IN_PROCESS_ENV, "").strip() not in ("", "0"):
        return False
    _child_ran = True
    _announce()
    env = {**os.environ, CHILD_ENV: "1", QUIET_ENV: "1",
           "PYTHONPATH": os.pathsep.join(p for p in (str(PACKAGE_DIR.parent), os.environ.get("PYTHONPATH")) if p)}
    try:
        done = subprocess.run([sys.executable, "-m", f"{PACKAGE_DIR.name}.cli", "compile"], env=env,
                              capture_output=True, text=True, timeout=3600)
    except (OSError, subprocess.SubprocessError) as exc:
        warnings.warn(f"planing-env: the compile process could not run ({exc}); compiling in this process",
                      stacklevel=2)
        return False
    if done.returncode != 0:
        tail = " | ".join(done.stderr.strip().splitlines()[-3:])
        warnings.warn(f"planing-env: the compile process failed ({tail}); compiling in this process", stacklevel=2)
        return False
    return True


def _compiling_here() -> None:
    global _compiled_here
    _compiled_here = True
    _announce()


class _HashDirCache(_caching.FunctionCache):
    """A function's cache in the hash directory. A package function missing from it is first built by a
    child process (:func:`_compile_in_child`); the first compilation of the process is announced."""

    _impl_class = _HashDirCacheImpl

    def load_overload(self, sig, target_context):
        data = super().load_overload(sig, target_context)
        if data is None and self._impl.locator.in_package and _compile_in_child():
            data = super().load_overload(sig, target_context)
        if data is None:  # numba compiles now
            _compiling_here()
        return data


class _NoCache(_caching.NullCache):
    """No disk cache (no writable directory); still announces the first compilation."""

    def load_overload(self, sig, target_context):
        _compiling_here()


def _cached(dispatcher):
    """Give a numba dispatcher the package's cache (in place of numba's ``cache=True``)."""
    if not isinstance(dispatcher, Dispatcher):  # NUMBA_DISABLE_JIT=1
        return dispatcher
    try:
        dispatcher._cache = _HashDirCache(dispatcher.py_func)
    except OSError:
        dispatcher._cache = _NoCache()
    return dispatcher


def entry_point(dispatcher, *args):
    """The compiled function of ``dispatcher`` for the types of ``args``, to call without numba's type
    dispatch (which types every argument anew at every call: for the env's named tuples of ~40 arrays
    that is ~10 µs a call, the entry point ~2 µs). Compiles, or loads from the cache, if needed. The
    caller must pass arguments of exactly these types (its own arrays, built once); without JIT
    (``NUMBA_DISABLE_JIT=1``) it is the Python function."""
    if not isinstance(dispatcher, Dispatcher):
        return dispatcher
    signature = tuple(dispatcher.typeof_pyval(a) for a in args)
    dispatcher.compile(signature)
    return dispatcher.overloads[signature].entry_point


# Every function compiled without reference counts.
NO_REFCOUNT_DISPATCHERS: list = []


def _holds_array(numba_type) -> bool:
    from numba.core import types

    if isinstance(numba_type, types.Array):
        return True
    return isinstance(numba_type, types.BaseTuple) and any(_holds_array(t) for t in numba_type.types)


def _refuse_array_results(dispatcher) -> None:
    """Make every build of ``dispatcher`` (compiled, or loaded from the cache) fail if it returns an array:
    a caller that counts references would release one it was never given."""
    add_overload = dispatcher.add_overload

    def checked_add_overload(cres):
        if _holds_array(cres.signature.return_type):
            raise TypeError(f"{dispatcher.py_func.__qualname__} is compiled without reference counts "
                            f"(jit_noalloc) and must not return an array; it returns {cres.signature.return_type}")
        add_overload(cres)

    dispatcher.add_overload = checked_add_overload


def _decorator(func=None, /, *, parallel: bool = False, refcounts: bool = True, **options):
    if func is None:
        return partial(_decorator, parallel=parallel, refcounts=refcounts, **options)
    if parallel:  # (not parallel=False: the options stay exactly numba's defaults)
        options["parallel"] = True
    if not refcounts:
        options["_nrt"] = False
    dispatcher = _cached(njit(**{**OPTIONS, **options})(func))
    if not refcounts and isinstance(dispatcher, Dispatcher):
        _refuse_array_results(dispatcher)
        NO_REFCOUNT_DISPATCHERS.append(dispatcher)
    return dispatcher


jit = partial(_decorator, parallel=False)
jit.__doc__ = "``numba.njit`` with the package's options and cache; ``@jit`` or ``@jit(inline=...)``."
jit_noalloc = partial(_decorator, parallel=False, refcounts=False)
jit_noalloc.__doc__ = ("As :data:`jit`, without numba's reference counting, for the kernel's hot path: the function "
                       "allocates no array (numba refuses to compile one that does) and returns none; its array "
                       "arguments and the views it makes are borrowed from the caller. ``@jit_noalloc``.")
jit_parallel = partial(_decorator, parallel=True)
jit_parallel.__doc__ = "As :data:`jit`, with ``parallel=True`` (for ``prange`` loops)."
jit_ordered = partial(_decorator, parallel=False, fastmath=FASTMATH - {"reassoc"})
jit_ordered.__doc__ = ("As :data:`jit`, without reassociation: for sums whose order is part of the result (the "
                       "env's reward).")
