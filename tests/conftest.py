import compileall
import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))

#: The README's test command runs the suite on every core, tests that share a process-wide
#: resource (``xdist_group``) on one worker.
DEFAULT_WORKERS = "auto"
DEFAULT_DIST = "loadgroup"


@pytest.hookimpl(tryfirst=True)
def pytest_cmdline_main(config):
    """``-n auto --dist loadgroup`` unless the command line chose (``-n 0``, ``-n 4``,
    ``--dist load``): set here, not in ``addopts``, so that ``-p no:xdist`` still runs the
    suite in one process.  A worker (which has ``workerinput``) runs what it is sent."""
    if not config.pluginmanager.hasplugin("xdist"):
        return
    if hasattr(config, "workerinput"):
        # the worker parses the same command line: it learns the controller's mode from it
        config.option.loadgroup = config.workerinput.get("shapedsl_dist") == "loadgroup"
        return
    if config.option.numprocesses is None:
        config.option.numprocesses = DEFAULT_WORKERS
        if config.option.dist == "no":
            config.option.dist = DEFAULT_DIST


def pytest_configure(config):
    """Before any worker starts: the package's bytecode, once.  The sandbox worker process
    cannot write it (RLIMIT_FSIZE is 0) and starts for every isolated call, and with
    PYTHONDONTWRITEBYTECODE nothing else writes it, so each start compiled every module it
    imports from source again; what compileall writes is what CPython writes by default."""
    if hasattr(config, "workerinput"):
        return
    spec = importlib.util.find_spec("shapedsl")      # finds the package without importing it
    for folder in spec.submodule_search_locations or ():
        compileall.compile_dir(folder, quiet=2)     # a read-only install has its own already


@pytest.hookimpl(optionalhook=True)
def pytest_configure_node(node):
    """xdist's hook on the controller: tells each worker the distribution mode chosen above."""
    node.workerinput["shapedsl_dist"] = node.config.option.dist


_SHARED_SCOPES = ("module", "class", "package")


def pytest_collection_modifyitems(config, items):
    """Tests that share a module-scoped fixture (a validated seed set, a recorded pipeline run,
    a trained model) run on one xdist worker, which builds the fixture once: each module's such
    tests are one ``xdist_group``, unless a test names its own group."""
    for item in items:
        info = getattr(item, "_fixtureinfo", None)     # pytest's; without it nothing is grouped
        if info is None or item.get_closest_marker("xdist_group"):
            continue
        if any(defs and defs[-1].scope in _SHARED_SCOPES for defs in info.name2fixturedefs.values()):
            item.add_marker(pytest.mark.xdist_group(item.nodeid.split("::")[0]))
