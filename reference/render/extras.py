"""Optional dependencies: import them on first use, or say which extra installs them."""
from __future__ import annotations

import importlib

EXTRA = "plot"
INSTALL = f'pip install ".[{EXTRA}]"'
PACKAGES = {"PIL": "Pillow", "imageio_ffmpeg": "imageio-ffmpeg", "matplotlib": "matplotlib"}


class MissingExtra(RuntimeError):
    """An optional dependency is not installed; the message says what to install."""


def require(module: str, purpose: str):
    """Import and return ``module``, or raise MissingExtra naming the extra to install."""
    try:
        return importlib.import_module(module)
    except ImportError:
        package = PACKAGES.get(module.partition(".")[0], module)
        raise MissingExtra(f"{purpose} needs {package}, which is not installed; install the "
                           f"'{EXTRA}' extra: {INSTALL} (or: pip install {package})") from None


def available(module: str) -> bool:
    try:
        importlib.import_module(module)
    except ImportError:
        return False
    return True
