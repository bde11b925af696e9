"""``python -m symeom``: the ``symeom`` command."""

from .cli import run

if __name__ == "__main__":
    run()
