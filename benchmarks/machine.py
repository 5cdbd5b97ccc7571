"""The machine the numbers were measured on: what the table's header says."""

from __future__ import annotations

import datetime
import os
import platform
import sys
from importlib import metadata


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as cpuinfo:
            for line in cpuinfo:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _version(package: str) -> str:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return "not installed"


def _blas() -> str:
    """The BLAS numpy runs: from threadpoolctl if installed (the library actually loaded, its
    kernel and threads), else from numpy's build configuration."""
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        threadpool_info = None
    if threadpool_info is not None:
        import numpy  # noqa: F401  (load its BLAS before asking)

        pools = [p for p in threadpool_info() if p.get("user_api") == "blas"]
        if pools:
            return "; ".join(f"{p.get('internal_api')} {p.get('version')}, "
                             f"{p.get('architecture')} kernel, {p.get('num_threads')} threads"
                             for p in pools)
    import numpy

    try:
        blas = numpy.show_config(mode="dicts")["Build Dependencies"]["blas"]
        return f"{blas.get('name')} {blas.get('version')} (numpy's build configuration)"
    except Exception:  # noqa: BLE001 - older numpy: no dict mode
        return "unknown"


def _load() -> str:
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "unknown"


def describe() -> list[str]:
    """Markdown lines: date, CPU, cores, load, Python and library versions, BLAS."""
    cores = os.cpu_count()
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else cores
    blas_env = ", ".join(f"{k}={os.environ[k]}" for k in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE",
                                                           "OMP_NUM_THREADS",
                                                           "OPENBLAS_NUM_THREADS")
                         if k in os.environ) or "none of OPENBLAS_CORETYPE, OPENBLAS_L2_SIZE set"
    versions = ", ".join(f"{p} {_version(p)}" for p in ("numpy", "scipy", "matplotlib", "ipympl",
                                                        "ipywidgets", "pillow", "nbval"))
    return [
        f"- date: {datetime.datetime.now().astimezone():%Y-%m-%d %H:%M %Z}",
        f"- CPU: {_cpu_model()}, {cores} cores ({usable} usable), {platform.machine()}, "
        f"{platform.system()} {platform.release()}",
        f"- load average (1, 5, 15 min) at start: {_load()}",
        f"- Python {platform.python_version()} ({sys.implementation.name}); {versions}",
        f"- BLAS: {_blas()}; environment: {blas_env}",
    ]


def load_average() -> str:
    return _load()
