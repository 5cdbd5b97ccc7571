"""``python -m planar3r``: the same command line as the installed ``planar3r`` script."""

from .cli import main

if __name__ == "__main__":
    raise SystemExit(main())
